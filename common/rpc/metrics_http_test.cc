#include "common/rpc/metrics_http.h"

#include <prometheus/counter.h>
#include <prometheus/registry.h>

#include "absl/strings/str_cat.h"
#include "common/testing/service_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::rpc {
namespace {

using ::testing::HasSubstr;

TEST(MetricsHttpServerTest, ServesTheRegistryOnMetricsAnd404Elsewhere) {
  auto registry = std::make_shared<prometheus::Registry>();
  prometheus::BuildCounter().Name("negrasp_test_total").Help("a test counter").Register(*registry)
      .Add({{"service", "unit"}})
      .Increment(3);
  MetricsHttpServer server(registry);
  ASSERT_TRUE(server.Start("127.0.0.1:0").ok());
  ASSERT_GT(server.port(), 0);
  auto body = testing::HttpGet(absl::StrCat("http://127.0.0.1:", server.port(), "/metrics"));
  ASSERT_TRUE(body.ok()) << body.status();
  EXPECT_THAT(*body, HasSubstr("# TYPE negrasp_test_total counter"));
  EXPECT_THAT(*body, HasSubstr("negrasp_test_total{service=\"unit\"} 3"));
  auto missing = testing::HttpGet(absl::StrCat("http://127.0.0.1:", server.port(), "/secret"));
  EXPECT_FALSE(missing.ok());
  EXPECT_THAT(std::string(missing.status().message()), HasSubstr("404"));
}

TEST(MetricsHttpServerTest, RejectsBadAddresses) {
  MetricsHttpServer server(std::make_shared<prometheus::Registry>());
  EXPECT_EQ(server.Start("no-port").code(), absl::StatusCode::kInvalidArgument);
  MetricsHttpServer other(std::make_shared<prometheus::Registry>());
  EXPECT_EQ(other.Start("example.com:80").code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace negrasp::rpc
