#include "common/rpc/metrics_http.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <prometheus/counter.h>
#include <prometheus/registry.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/synchronization/notification.h"
#include "absl/time/time.h"
#include "common/testing/service_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::rpc {
namespace {

using ::testing::HasSubstr;

TEST(MetricsHttpServerTest, ServesTheRegistryOnMetricsAnd404Elsewhere) {
  auto registry = std::make_shared<prometheus::Registry>();
  prometheus::BuildCounter()
      .Name("negrasp_test_total")
      .Help("a test counter")
      .Register(*registry)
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

TEST(MetricsHttpServerTest, HandlersGetMethodPathHeadersAndBody) {
  MetricsHttpServer server(std::make_shared<prometheus::Registry>());
  server.set_max_body_bytes(1000);
  server.Handle("POST", "/v1/echo", [](const HttpRequest& r) {
    const auto token = r.headers.find("authorization");
    return HttpResponse{201, "application/json",
                        absl::StrCat(r.method, " ", r.path, " [", r.body, "] ",
                                     token == r.headers.end() ? "-" : token->second)};
  });
  ASSERT_TRUE(server.Start("127.0.0.1:0").ok());
  const std::string url = absl::StrCat("http://127.0.0.1:", server.port());
  const std::string body(900, 'x');  // several recv() calls on the server
  auto reply = testing::HttpPost(url + "/v1/echo?q=1", body, {"Authorization: Bearer t"});
  ASSERT_TRUE(reply.ok()) << reply.status();
  EXPECT_EQ(reply->status, 201);
  EXPECT_EQ(reply->body, absl::StrCat("POST /v1/echo [", body, "] Bearer t"));
  EXPECT_EQ(testing::HttpPost(url + "/v1/echo", std::string(1001, 'x'))->status, 413);
  EXPECT_EQ(testing::HttpPost(url + "/v1/other", "{}")->status, 404);
  // /metrics still answers beside the handlers.
  EXPECT_TRUE(testing::HttpGet(absl::StrCat("http://127.0.0.1:", server.port(), "/metrics")).ok());
}

// A browser opens connections before it has a request for them; one that stays silent past the
// server's read timeout must be closed unanswered, and must not hold up other clients for longer.
TEST(MetricsHttpServerTest, ClosesASilentConnectionWithoutAnAnswer) {
  MetricsHttpServer server(std::make_shared<prometheus::Registry>());
  ASSERT_TRUE(server.Start("127.0.0.1:0").ok());
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(server.port()));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  timeval timeout{10, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  char buf[64];
  // The server closes after its read timeout: end of stream, no bytes.
  EXPECT_EQ(recv(fd, buf, sizeof(buf), 0), 0);
  close(fd);
  auto body = testing::HttpGet(absl::StrCat("http://127.0.0.1:", server.port(), "/healthz"));
  ASSERT_TRUE(body.ok()) << body.status();
  EXPECT_EQ(*body, "ok\n");
}

// Routes are literal paths: a '.' in one matches only a '.'.
TEST(MetricsHttpServerTest, RoutesMatchTheirPathLiterally) {
  MetricsHttpServer server(std::make_shared<prometheus::Registry>());
  server.Handle("GET", "/viewer/viewer.js", [](const HttpRequest&) {
    return HttpResponse{200, "text/javascript", "js"};
  });
  ASSERT_TRUE(server.Start("127.0.0.1:0").ok());
  const std::string url = absl::StrCat("http://127.0.0.1:", server.port());
  auto js = testing::HttpGet(url + "/viewer/viewer.js");
  ASSERT_TRUE(js.ok()) << js.status();
  EXPECT_EQ(*js, "js");
  EXPECT_THAT(std::string(testing::HttpGet(url + "/viewer/viewerxjs").status().message()),
              HasSubstr("404"));
  // The method is part of the route.
  EXPECT_EQ(testing::HttpPost(url + "/viewer/viewer.js", "")->status, 404);
}

// A handler holds its thread for as long as it runs (a grasp: about a second); scrapes still
// answer meanwhile, and handlers beyond kMaxHandlerThreads get 503 instead of a queue.
TEST(MetricsHttpServerTest, SlowHandlersNeitherBlockScrapesNorQueueBeyondTheLimit) {
  MetricsHttpServer server(std::make_shared<prometheus::Registry>());
  std::atomic<int> entered{0};
  absl::Notification release;
  server.Handle("POST", "/slow", [&](const HttpRequest&) {
    ++entered;
    release.WaitForNotificationWithTimeout(absl::Seconds(30));
    return HttpResponse{200, "text/plain", "done"};
  });
  ASSERT_TRUE(server.Start("127.0.0.1:0").ok());
  const std::string url = absl::StrCat("http://127.0.0.1:", server.port());
  std::vector<std::thread> callers;
  std::vector<int> statuses(MetricsHttpServer::kMaxHandlerThreads, 0);
  for (int i = 0; i < MetricsHttpServer::kMaxHandlerThreads; ++i) {
    callers.emplace_back([&, i] {
      auto reply = testing::HttpPost(url + "/slow", "");
      if (reply.ok()) statuses[i] = reply->status;
    });
  }
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (entered < MetricsHttpServer::kMaxHandlerThreads &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(entered, MetricsHttpServer::kMaxHandlerThreads);
  EXPECT_TRUE(testing::HttpGet(url + "/metrics").ok());
  auto over = testing::HttpPost(url + "/slow", "");
  ASSERT_TRUE(over.ok()) << over.status();
  EXPECT_EQ(over->status, 503);
  EXPECT_THAT(over->body, HasSubstr("too many requests in flight"));
  release.Notify();
  for (std::thread& t : callers) t.join();
  for (int status : statuses) EXPECT_EQ(status, 200);
}

TEST(MetricsHttpServerTest, RejectsRoutesWithAnUnsupportedMethod) {
  MetricsHttpServer server(std::make_shared<prometheus::Registry>());
  server.Handle("BREW", "/coffee", [](const HttpRequest&) { return HttpResponse{}; });
  EXPECT_EQ(server.Start("127.0.0.1:0").code(), absl::StatusCode::kInvalidArgument);
}

TEST(MetricsHttpServerTest, RejectsBadAddresses) {
  MetricsHttpServer server(std::make_shared<prometheus::Registry>());
  EXPECT_EQ(server.Start("no-port").code(), absl::StatusCode::kInvalidArgument);
  MetricsHttpServer other(std::make_shared<prometheus::Registry>());
  EXPECT_EQ(other.Start("example.com:80").code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace negrasp::rpc
