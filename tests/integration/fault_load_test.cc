// The fault and load suite (bounded in time and count, loopback only): a concurrency ramp past
// capacity, a sampler replica killed in the middle of a batch stream, the parser's LLM endpoint
// down, physics down with optional and with required validation, and queued requests whose
// deadline passed being dropped before they reach the model.
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/integration/cluster.h"

namespace negrasp {
namespace {

using ::testing::HasSubstr;
using testing::LocalCluster;

std::chrono::system_clock::time_point In(std::chrono::milliseconds ms) {
  return std::chrono::system_clock::now() + ms;
}

TEST(FaultLoadTest, ConcurrencyRampPastCapacityAnswersEveryRequest) {
  LocalCluster cluster;
  // The gateway admits 2 calls at once; the ramp sends up to 12.
  testing::ClusterOptions options;
  options.gateway_args = {"--max_inflight=2"};
  ASSERT_TRUE(cluster.Start(options).ok());
  auto stub = cluster.GatewayStub();
  for (int level : {1, 4, 12}) {
    absl::Mutex mu;
    std::map<std::string, int> codes;
    std::vector<double> accepted_s;
    std::vector<std::thread> threads;
    for (int i = 0; i < level; ++i) {
      threads.emplace_back([&, i] {
        grpc::ClientContext ctx;
        ctx.set_deadline(In(std::chrono::seconds(120)));
        v1::GraspRequest request = LocalCluster::MugRequest(4, 5);
        request.set_request_id(absl::StrCat("ramp-", level, "-", i));
        v1::GraspResponse response;
        const auto t0 = std::chrono::steady_clock::now();
        grpc::Status s = stub->Grasp(&ctx, request, &response);
        const double dt =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        absl::MutexLock lock(&mu);
        ++codes[s.ok() ? "OK" : absl::StrCat(s.error_code())];
        if (s.ok()) accepted_s.push_back(dt);
      });
    }
    for (auto& t : threads) t.join();
    int answered = 0;
    for (const auto& [code, n] : codes) {
      answered += n;
      EXPECT_TRUE(code == "OK" || code == absl::StrCat(grpc::StatusCode::RESOURCE_EXHAUSTED))
          << "level " << level << " got code " << code;
    }
    EXPECT_EQ(answered, level) << "every request answered";
    EXPECT_GE(codes["OK"], std::min(level, 2));
    if (level == 12) {
      EXPECT_GT(codes[absl::StrCat(grpc::StatusCode::RESOURCE_EXHAUSTED)], 0);
    }
    std::sort(accepted_s.begin(), accepted_s.end());
    const double p99 = accepted_s.empty() ? 0 : accepted_s[(accepted_s.size() * 99 - 1) / 100];
    std::cout << "ramp level " << level << ": " << codes["OK"] << " OK, "
              << codes[absl::StrCat(grpc::StatusCode::RESOURCE_EXHAUSTED)]
              << " RESOURCE_EXHAUSTED, p99 of accepted " << p99 << " s\n";
  }
  EXPECT_GT(
      testing::ScrapeSample(cluster.gateway(), "negrasp_rpc_rejected_total{reason=\"overload\""),
      0);
}

TEST(FaultLoadTest, KillingASamplerReplicaMidStreamLosesNoRequest) {
  LocalCluster cluster;
  testing::ClusterOptions options;
  options.sampler_replicas = 2;
  options.gateway_args = {"--stream_concurrency=2"};
  ASSERT_TRUE(cluster.Start(options).ok());
  auto stub = cluster.GatewayStub();
  grpc::ClientContext ctx;
  ctx.set_deadline(In(std::chrono::seconds(240)));
  auto stream = stub->GraspStream(&ctx);
  constexpr int kRequests = 12;
  std::map<std::string, int> responses;
  std::atomic<int> received{0};
  absl::Mutex mu;
  std::thread reader([&] {
    v1::GraspResponse response;
    while (stream->Read(&response)) {
      absl::MutexLock lock(&mu);
      ++responses[response.request_id()];
      EXPECT_EQ(response.code(), 0) << response.request_id() << ": " << response.error();
      ++received;
    }
  });
  for (int i = 0; i < kRequests; ++i) {
    v1::GraspRequest request = LocalCluster::MugRequest(4, 10);
    request.set_request_id(absl::StrCat("stream-", i));
    ASSERT_TRUE(stream->Write(request));
  }
  stream->WritesDone();
  // Kill one replica once a few answers are back: its in-flight calls fail over.
  while (received.load() < 3) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  cluster.sampler(0).Kill();
  reader.join();
  grpc::Status s = stream->Finish();
  EXPECT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(static_cast<int>(responses.size()), kRequests);
  for (const auto& [id, n] : responses) EXPECT_EQ(n, 1) << id << " answered " << n << " times";
}

TEST(FaultLoadTest, LlmDownFallsBackToRulesAndSaysSo) {
  LocalCluster cluster;
  testing::ClusterOptions options;
  options.parser_args = {"--llm_base_url=http://127.0.0.1:1/v1", "--llm_model=test",
                         "--default_backend=llm", "--llm_timeout_ms=500"};
  ASSERT_TRUE(cluster.Start(options).ok());
  auto stub = cluster.GatewayStub();
  grpc::ClientContext ctx;
  ctx.set_deadline(In(std::chrono::seconds(60)));
  v1::GraspResponse response;
  grpc::Status s = stub->Grasp(&ctx, LocalCluster::MugRequest(), &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(response.parse().backend(), "rules");
  EXPECT_TRUE(response.parse().fell_back());
  EXPECT_THAT(response.parse().fallback_reason(), HasSubstr("llm"));
  EXPECT_EQ(response.parse().forbidden_part(), "mug_handle");
}

TEST(FaultLoadTest, PhysicsDownIsReportedOrFailsTheRequestWhenRequired) {
  LocalCluster cluster;
  testing::ClusterOptions options;
  options.start_physics = false;
  ASSERT_TRUE(cluster.Start(options).ok());
  auto stub = cluster.GatewayStub();
  {
    grpc::ClientContext ctx;
    ctx.set_deadline(In(std::chrono::seconds(60)));
    v1::GraspRequest request = LocalCluster::MugRequest();
    request.set_validate(true);
    v1::GraspResponse response;
    grpc::Status s = stub->Grasp(&ctx, request, &response);
    ASSERT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(response.physics().state(), v1::PHYSICS_STATE_UNAVAILABLE);
    EXPECT_EQ(response.pose().joints_size(), 22);
  }
  {
    grpc::ClientContext ctx;
    ctx.set_deadline(In(std::chrono::seconds(60)));
    v1::GraspRequest request = LocalCluster::MugRequest();
    request.set_validate(true);
    request.set_physics_required(true);
    v1::GraspResponse response;
    grpc::Status s = stub->Grasp(&ctx, request, &response);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE);
    EXPECT_THAT(s.error_message(), HasSubstr("validate"));
  }
}

TEST(FaultLoadTest, ExpiredQueuedRequestsAreDroppedBeforeTheModel) {
  LocalCluster cluster;
  // A long batching delay keeps jobs queued, so short deadlines expire while they wait.
  testing::ClusterOptions options;
  options.sampler_args = {"--intra_op_threads=1", "--batching=true", "--max_queue_delay_us=400000",
                          "--max_batch_rows=100000"};
  ASSERT_TRUE(cluster.Start(options).ok());
  auto stub = cluster.GatewayStub();
  std::vector<std::thread> threads;
  std::atomic<int> deadline_exceeded{0};
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&] {
      grpc::ClientContext ctx;
      ctx.set_deadline(In(std::chrono::milliseconds(600)));
      v1::GraspResponse response;
      grpc::Status s = stub->Grasp(&ctx, LocalCluster::MugRequest(16, 25), &response);
      if (s.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED) ++deadline_exceeded;
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(deadline_exceeded.load(), 4);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const double dropped =
      testing::ScrapeSample(cluster.sampler(), "negrasp_sampler_dropped_jobs_total");
  const double rejected = testing::ScrapeSample(
      cluster.sampler(), "negrasp_rpc_rejected_total{reason=\"deadline_expired\"");
  EXPECT_GT(dropped + rejected, 0) << "expired work must be dropped and counted";
}

}  // namespace
}  // namespace negrasp
