// Integration tests of the five real service binaries on ephemeral loopback ports: health,
// reflection, metrics, bad input, message limits, deadlines, graceful drain and round robin.
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/testing/service_process.h"
#include "gmock/gmock.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "grpc/reflection/v1alpha/reflection.grpc.pb.h"
#include "gtest/gtest.h"
#include "negrasp/v1/gateway.grpc.pb.h"
#include "negrasp/v1/physics.grpc.pb.h"
#include "negrasp/v1/sampler.grpc.pb.h"
#include "proto/enum_names.h"
#include "tests/integration/cluster.h"

namespace negrasp {
namespace {

using testing::ChannelTo;
using ::testing::HasSubstr;
using testing::ServiceProcess;

void SetDeadline(grpc::ClientContext* ctx, std::chrono::milliseconds ms) {
  ctx->set_deadline(std::chrono::system_clock::now() + ms);
}

// The field of the one google.rpc.BadRequest violation in a reply's status details (the
// grpc-status-details-bin trailer), or why there is none.
std::string ViolatedFieldOf(const grpc::Status& s) {
  google::rpc::Status details;
  if (!details.ParseFromString(s.error_details())) return "(unreadable status details)";
  if (details.code() != static_cast<int>(s.error_code()) ||
      details.message() != s.error_message()) {
    return "(status details disagree with the status)";
  }
  google::rpc::BadRequest bad_request;
  if (details.details_size() != 1 || !details.details(0).UnpackTo(&bad_request) ||
      bad_request.field_violations_size() != 1) {
    return "(no single BadRequest field violation)";
  }
  return bad_request.field_violations(0).field();
}

class ServicesTest : public ::testing::Test {
 protected:
  void StartAll(int sampler_replicas = 1, std::vector<std::string> gateway_args = {}) {
    testing::ClusterOptions options;
    options.sampler_replicas = sampler_replicas;
    options.gateway_args = std::move(gateway_args);
    absl::Status started = cluster_.Start(options);
    ASSERT_TRUE(started.ok()) << started;
    stub_ = cluster_.GatewayStub();
  }
  static v1::GraspRequest MugRequest() {
    v1::GraspRequest r = testing::LocalCluster::MugRequest(/*particles=*/8, /*steps=*/10);
    r.set_request_id("it-1");
    return r;
  }

  testing::LocalCluster cluster_;
  std::unique_ptr<v1::GraspGateway::Stub> stub_;
};

TEST_F(ServicesTest, EveryServiceServesHealthReflectionAndMetrics) {
  ASSERT_NO_FATAL_FAILURE(StartAll());
  const std::vector<std::pair<ServiceProcess*, std::string>> services = {
      {&cluster_.gateway(), "negrasp.v1.GraspGateway"},
      {&cluster_.parser(), "negrasp.v1.InstructionParser"},
      {&cluster_.grounding(), "negrasp.v1.PartGrounding"},
      {&cluster_.sampler(), "negrasp.v1.GraspSampler"},
      {&cluster_.physics(), "negrasp.v1.PhysicsValidator"}};
  for (const auto& [process, name] : services) {
    // Per-service health status.
    EXPECT_TRUE(process->WaitServing(std::chrono::seconds(5), name).ok()) << name;
    // Reflection lists the service.
    auto reflection = grpc::reflection::v1alpha::ServerReflection::NewStub(ChannelTo(*process));
    grpc::ClientContext ctx;
    SetDeadline(&ctx, std::chrono::seconds(5));
    auto stream = reflection->ServerReflectionInfo(&ctx);
    grpc::reflection::v1alpha::ServerReflectionRequest request;
    request.set_list_services("");
    ASSERT_TRUE(stream->Write(request));
    stream->WritesDone();
    grpc::reflection::v1alpha::ServerReflectionResponse response;
    ASSERT_TRUE(stream->Read(&response)) << name;
    std::vector<std::string> listed;
    for (const auto& s : response.list_services_response().service()) listed.push_back(s.name());
    EXPECT_THAT(listed, ::testing::Contains(name));
    EXPECT_TRUE(stream->Finish().ok());
    // /metrics shows the request counter, with the health and reflection calls just made.
    auto metrics =
        testing::HttpGet(absl::StrCat("http://127.0.0.1:", process->metrics_port(), "/metrics"));
    ASSERT_TRUE(metrics.ok()) << metrics.status();
    EXPECT_THAT(*metrics, HasSubstr("negrasp_rpc_requests_total{"));
    EXPECT_THAT(*metrics, HasSubstr("method=\"/grpc.health.v1.Health/Check\""));
    EXPECT_THAT(*metrics, HasSubstr("negrasp_rpc_duration_seconds_bucket"));
    EXPECT_THAT(*metrics, HasSubstr("negrasp_build_info"));
  }
}

TEST_F(ServicesTest, BadInputGetsInvalidArgumentNamingTheField) {
  ASSERT_NO_FATAL_FAILURE(StartAll());
  struct Case {
    std::string name;
    std::function<void(v1::GraspRequest*)> mutate;
    std::string message;
    std::string field;  // the BadRequest field violation's
  };
  const std::vector<Case> cases = {
      {"nan",
       [](v1::GraspRequest* r) {
         for (int i = 0; i < 9; ++i) r->mutable_object()->mutable_points()->add_xyz(0.01f * i);
         r->mutable_object()->mutable_points()->set_xyz(5, std::nanf(""));
       },
       "object.points.xyz[5]: not finite", "object.points.xyz[5]"},
      {"empty instruction", [](v1::GraspRequest* r) { r->set_instruction(""); }, "instruction",
       "instruction"},
      {"ragged cloud",
       [](v1::GraspRequest* r) { r->mutable_object()->mutable_points()->add_xyz(1.f); },
       "object.points.xyz", "object.points.xyz"},
      {"no category", [](v1::GraspRequest* r) { r->mutable_object()->set_category(""); },
       "object.category", "object.category"},
      {"physics-checked without physics",
       [](v1::GraspRequest* r) { r->set_physics_checked_selection(true); },
       "physics_checked_selection: needs validate", "physics_checked_selection"},
      {"refine top_k",
       [](v1::GraspRequest* r) { r->mutable_steering()->mutable_refine()->set_top_k(1000); },
       "steering.refine.top_k", "steering.refine.top_k"},
      {"no geometry and no built-in example",
       [](v1::GraspRequest* r) { r->mutable_object()->set_category("spaceship"); },
       "object: neither mesh nor points given", "object"},
  };
  for (const Case& c : cases) {
    v1::GraspRequest request = MugRequest();
    c.mutate(&request);
    grpc::ClientContext ctx;
    SetDeadline(&ctx, std::chrono::seconds(10));
    v1::GraspResponse response;
    grpc::Status s = stub_->Grasp(&ctx, request, &response);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.name;
    EXPECT_THAT(s.error_message(), HasSubstr(c.message)) << c.name;
    EXPECT_EQ(ViolatedFieldOf(s), c.field) << c.name;
  }
  // An empty cloud straight at the sampler, and a wrong-length pose at physics.
  {
    auto sampler = v1::GraspSampler::NewStub(ChannelTo(cluster_.sampler()));
    grpc::ClientContext ctx;
    SetDeadline(&ctx, std::chrono::seconds(10));
    v1::SampleRequest request;
    request.set_prompt_a("Grasp the mug by the body");
    v1::SampleResponse response;
    grpc::Status s = sampler->Sample(&ctx, request, &response);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(s.error_message(), HasSubstr("points"));
    EXPECT_EQ(ViolatedFieldOf(s), "points");
  }
  {
    auto physics = v1::PhysicsValidator::NewStub(ChannelTo(cluster_.physics()));
    grpc::ClientContext ctx;
    SetDeadline(&ctx, std::chrono::seconds(10));
    v1::ValidateRequest request;
    auto* mesh = request.mutable_object()->mutable_mesh();
    const float v[] = {0, 0, 0, 0.05f, 0, 0, 0, 0.05f, 0, 0, 0, 0.05f};
    for (float x : v) mesh->add_vertices(x);
    const uint32_t t[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    for (uint32_t i : t) mesh->add_triangles(i);
    auto* pose = request.add_poses();
    for (int i = 0; i < 3; ++i) pose->add_translation(0);
    for (int i = 0; i < 3; ++i) pose->add_axis_angle(0);
    for (int i = 0; i < 21; ++i) pose->add_joints(0);
    v1::ValidateResponse response;
    grpc::Status s = physics->Validate(&ctx, request, &response);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(s.error_message(), HasSubstr("joints"));
    EXPECT_EQ(ViolatedFieldOf(s), "poses[0].joints");
  }
}

TEST_F(ServicesTest, OversizedMessageIsResourceExhausted) {
  ASSERT_NO_FATAL_FAILURE(StartAll(1, {"--max_message_bytes=1000000"}));
  v1::GraspRequest request = MugRequest();
  for (int i = 0; i < 3 * 100000; ++i) request.mutable_object()->mutable_points()->add_xyz(0.f);
  ASSERT_GT(request.ByteSizeLong(), 1000000u);
  grpc::ClientContext ctx;
  SetDeadline(&ctx, std::chrono::seconds(10));
  v1::GraspResponse response;
  grpc::Status s = stub_->Grasp(&ctx, request, &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
}

TEST_F(ServicesTest, GraspRunsEveryStageAndReportsIt) {
  ASSERT_NO_FATAL_FAILURE(StartAll());
  grpc::ClientContext ctx;
  SetDeadline(&ctx, std::chrono::seconds(120));
  v1::GraspRequest request = MugRequest();
  request.set_validate(true);
  v1::GraspResponse response;
  grpc::Status s = stub_->Grasp(&ctx, request, &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(response.parse().forbidden_part(), "mug_handle");
  EXPECT_GT(response.forbidden_points(), 0);
  ASSERT_EQ(response.pose().joints_size(), 22);
  std::vector<std::string> stages;
  for (const auto& st : response.stages()) {
    stages.push_back(v1::StageName(st.stage()) + ":" + v1::StageCodeName(st.code()));
  }
  EXPECT_THAT(stages, ::testing::ElementsAre("parse:OK", "ground:OK", "sample:OK", "validate:OK"));
  EXPECT_EQ(response.physics().state(), v1::PHYSICS_STATE_VALIDATED);
  EXPECT_GT(response.sample().diagnostics().unique_particles_size(), 0);
}

TEST_F(ServicesTest, PhysicsCheckedSelectionValidatesRefinedCandidatesInOrder) {
  ASSERT_NO_FATAL_FAILURE(StartAll());
  grpc::ClientContext ctx;
  SetDeadline(&ctx, std::chrono::seconds(180));
  v1::GraspRequest request = MugRequest();
  request.set_validate(true);
  request.set_physics_checked_selection(true);
  request.set_return_all_particles(true);
  request.mutable_steering()->mutable_refine()->set_top_k(3);
  v1::GraspResponse response;
  grpc::Status s = stub_->Grasp(&ctx, request, &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  const auto& order = response.sample().diagnostics().candidate_order();
  ASSERT_EQ(order.size(), 3);
  const int tried = response.physics_candidates_tried();
  EXPECT_GE(tried, 1);
  EXPECT_LE(tried, 3);
  int validations = 0;
  for (const auto& st : response.stages()) validations += st.stage() == v1::STAGE_VALIDATE;
  EXPECT_EQ(validations, tried);
  EXPECT_EQ(response.physics().state(), v1::PHYSICS_STATE_VALIDATED);
  // The returned grasp is the tried-th candidate when it is stable; otherwise every candidate
  // was tried and the sampler's choice stands.
  const int chosen = response.sample().selected();
  if (response.physics().result().stable()) {
    EXPECT_EQ(chosen, order[tried - 1]);
  } else {
    EXPECT_EQ(tried, 3);
    EXPECT_EQ(chosen, order[0]);
  }
  for (int j = 0; j < 22; ++j) {
    EXPECT_EQ(response.pose().joints(j), response.sample().particles(chosen).pose().joints(j));
  }
}

TEST_F(ServicesTest, ShortDeadlinePropagatesAsDeadlineExceeded) {
  ASSERT_NO_FATAL_FAILURE(StartAll());
  v1::GraspRequest request = MugRequest();
  request.mutable_steering()->set_num_particles(256);
  request.mutable_steering()->set_num_steps(200);
  grpc::ClientContext ctx;
  SetDeadline(&ctx, std::chrono::milliseconds(500));
  v1::GraspResponse response;
  const auto start = std::chrono::steady_clock::now();
  grpc::Status s = stub_->Grasp(&ctx, request, &response);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << s.error_message();
  EXPECT_LT(seconds, 5.0);
  // The sampler saw the propagated deadline and stopped: its log records DEADLINE_EXCEEDED or
  // CANCELLED for Sample rather than finishing the whole 256 x 200 run.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const std::string log = cluster_.sampler().ReadLog();
  EXPECT_TRUE(log.find("\"code\":\"DEADLINE_EXCEEDED\"") != std::string::npos ||
              log.find("\"code\":\"CANCELLED\"") != std::string::npos)
      << log;
}

TEST_F(ServicesTest, SigtermDrainsInFlightCallAndExitsZero) {
  ASSERT_NO_FATAL_FAILURE(StartAll());
  v1::GraspRequest request = MugRequest();
  request.mutable_steering()->set_num_particles(64);
  request.mutable_steering()->set_num_steps(50);
  grpc::Status status;
  v1::GraspResponse response;
  std::thread call([&] {
    grpc::ClientContext ctx;
    SetDeadline(&ctx, std::chrono::seconds(120));
    status = stub_->Grasp(&ctx, request, &response);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const int gateway_exit = cluster_.gateway().Terminate(std::chrono::seconds(60));
  call.join();
  EXPECT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(gateway_exit, 0);
  EXPECT_THAT(cluster_.gateway().ReadLog(), HasSubstr("\"event\":\"draining\""));
}

TEST_F(ServicesTest, RoundRobinUsesBothReplicasAndSurvivesOneDying) {
  ASSERT_NO_FATAL_FAILURE(StartAll(/*sampler_replicas=*/2));
  auto sample_count = [](const ServiceProcess& p) {
    return testing::ScrapeSample(
        p, "negrasp_rpc_requests_total{code=\"OK\",method=\"/negrasp.v1.GraspSampler/Sample\"");
  };
  auto grasp = [&] {
    grpc::ClientContext ctx;
    SetDeadline(&ctx, std::chrono::seconds(60));
    v1::GraspRequest request = MugRequest();
    request.mutable_steering()->set_num_particles(4);
    request.mutable_steering()->set_num_steps(5);
    v1::GraspResponse response;
    return stub_->Grasp(&ctx, request, &response);
  };
  for (int i = 0; i < 6; ++i) {
    grpc::Status s = grasp();
    EXPECT_TRUE(s.ok()) << s.error_message();
  }
  EXPECT_GT(sample_count(cluster_.sampler(0)), 0);
  EXPECT_GT(sample_count(cluster_.sampler(1)), 0);
  cluster_.sampler(0).Kill();
  for (int i = 0; i < 4; ++i) {
    grpc::Status s = grasp();
    EXPECT_TRUE(s.ok()) << "after one replica died: " << s.error_message();
  }
}

}  // namespace
}  // namespace negrasp
