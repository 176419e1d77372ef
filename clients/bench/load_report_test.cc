#include "clients/bench/load_report.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::bench {
namespace {

TEST(LoadReportTest, AccountsLostAndDuplicated) {
  LoadReport r;
  r.Sent("a");
  r.Sent("b");
  r.Sent("c");
  r.Record("a", 0.1, "OK", "");
  r.Record("a", 0.1, "OK", "");           // duplicate
  r.Record("b", 0.2, "RESOURCE_EXHAUSTED", "queue full");
  r.Record("zzz", 0.2, "OK", "");         // never sent
  EXPECT_EQ(r.lost(), 1);                 // c
  EXPECT_EQ(r.duplicated(), 2);
  EXPECT_FALSE(r.Complete());
  EXPECT_EQ(r.codes().at("OK"), 1);
  EXPECT_EQ(r.codes().at("RESOURCE_EXHAUSTED"), 1);
}

TEST(LoadReportTest, QuantilesOverSuccessfulRequestsOnly) {
  LoadReport r;
  for (int i = 1; i <= 100; ++i) {
    const std::string id = std::to_string(i);
    r.Sent(id);
    r.Record(id, i * 0.001, "OK", "");
  }
  r.Sent("slow-error");
  r.Record("slow-error", 100.0, "UNAVAILABLE", "down");
  EXPECT_TRUE(r.Complete());
  EXPECT_DOUBLE_EQ(r.Quantile(0.5), 0.050);
  EXPECT_DOUBLE_EQ(r.Quantile(0.99), 0.099);
  EXPECT_DOUBLE_EQ(r.Quantile(1.0), 0.100);
  r.SetWallTime(2.0);
  const std::string text = r.Text("t");
  EXPECT_THAT(text, ::testing::HasSubstr("Requests/sec: 50.50"));
  EXPECT_THAT(text, ::testing::HasSubstr("every request got exactly one response"));
  EXPECT_THAT(r.CsvRow(4), ::testing::StartsWith("4,101,100,1,0,0,2.000,50.500,"));
}

}  // namespace
}  // namespace negrasp::bench
