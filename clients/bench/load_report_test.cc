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
  r.Record("a", 0.1, "OK", "");  // duplicate
  r.Record("b", 0.2, "RESOURCE_EXHAUSTED", "queue full");
  r.Record("zzz", 0.2, "OK", "");  // never sent
  EXPECT_EQ(r.lost(), 1);          // c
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

TEST(LoadReportTest, StageQuantilesFromSuccessfulResponsesOnly) {
  LoadReport r;
  for (int i = 1; i <= 10; ++i) {
    const std::string id = std::to_string(i);
    r.Sent(id);
    r.Record(id, 0.1, "OK", "", {{"parse", 0.001 * i}, {"sample", 0.01 * i}});
  }
  r.Sent("err");
  r.Record("err", 0.1, "INTERNAL", "boom", {{"parse", 5.0}});
  r.Record("1", 0.1, "OK", "", {{"parse", 9.0}});  // a duplicate adds no stage time
  const auto stages = r.Stages();
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages.at("parse").count, 10);
  EXPECT_DOUBLE_EQ(stages.at("parse").p50_s, 0.005);
  EXPECT_DOUBLE_EQ(stages.at("parse").max_s, 0.010);
  EXPECT_DOUBLE_EQ(stages.at("sample").p90_s, 0.09);
  EXPECT_NEAR(stages.at("sample").mean_s, 0.055, 1e-12);
  r.SetWallTime(1.0);
  const nlohmann::json j = r.Json();
  EXPECT_EQ(j["ok"], 10);
  EXPECT_EQ(j["duplicated"], 1);
  EXPECT_EQ(j["codes"]["INTERNAL"], 1);
  EXPECT_DOUBLE_EQ(j["stages"]["sample"]["p50_s"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(j["latency_s"]["p99"].get<double>(), 0.1);
  EXPECT_THAT(r.Text("t"), ::testing::HasSubstr("Server stages"));
}

}  // namespace
}  // namespace negrasp::bench
