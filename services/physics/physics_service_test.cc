// Starts the real negrasp-physics binary on an ephemeral port and calls
// Validate over gRPC.
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <memory>

#include "common/physics/testing/grasp_fixtures.h"
#include "common/testing/service_process.h"
#include "gmock/gmock.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "gtest/gtest.h"
#include "negrasp/v1/physics.grpc.pb.h"

namespace negrasp {
namespace {

using ::negrasp::testing::ServiceProcess;
using ::testing::HasSubstr;

void AddMesh(const geometry::TriangleMesh& mesh, v1::Mesh* out) {
  for (const auto& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) out->add_vertices(v[k]);
  }
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) out->add_triangles(static_cast<uint32_t>(t[k]));
  }
}

void AddPose(const physics::GraspPose& pose, v1::ValidateRequest* request) {
  v1::HandPose* p = request->add_poses();
  for (int k = 0; k < 3; ++k) p->add_translation(static_cast<float>(pose[k]));
  for (int k = 0; k < 3; ++k) p->add_axis_angle(static_cast<float>(pose[3 + k]));
  for (int k = 0; k < 22; ++k) p->add_joints(static_cast<float>(pose[6 + k]));
}

class PhysicsServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto process = ServiceProcess::Start("negrasp-physics", {"--threads=2"});
    ASSERT_TRUE(process.ok()) << process.status();
    process_ = std::move(*process);
    ASSERT_TRUE(process_->WaitServing().ok()) << process_->ReadLog();
    channel_ = grpc::CreateChannel(process_->address(), grpc::InsecureChannelCredentials());
    stub_ = v1::PhysicsValidator::NewStub(channel_);
  }

  grpc::Status Call(const v1::ValidateRequest& request, v1::ValidateResponse* response) {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    return stub_->Validate(&ctx, request, response);
  }

  std::unique_ptr<ServiceProcess> process_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::PhysicsValidator::Stub> stub_;
};

TEST_F(PhysicsServiceTest, ValidatesAPowerGraspAndAMissedOne) {
  const auto grasp = physics::testing::PowerGraspOnCylinder(0.02, 0.16);
  v1::ValidateRequest request;
  request.mutable_object()->set_id("cylinder");
  AddMesh(grasp.object, request.mutable_object()->mutable_mesh());
  AddPose(grasp.pose, &request);
  physics::testing::CylinderGrasp open = grasp;
  open.pose = physics::testing::Opened(grasp.pose);
  AddPose(physics::testing::MovedAway(open, 0.05), &request);
  v1::ValidateResponse response;
  grpc::Status s = Call(request, &response);
  ASSERT_TRUE(s.ok()) << s.error_message() << process_->ReadLog();
  ASSERT_EQ(response.results_size(), 2);
  const v1::PoseResult& held = response.results(0);
  EXPECT_TRUE(held.stable()) << held.reason();
  EXPECT_LT(held.max_penetration_m(), 0.001f);
  ASSERT_EQ(held.directions_size(), 6);
  EXPECT_EQ(held.directions(5).gravity_size(), 3);
  EXPECT_EQ(held.directions(5).gravity(2), -1.0f);
  for (const auto& d : held.directions()) {
    EXPECT_TRUE(d.held());
    EXPECT_GT(d.contact_count(), 0);
  }
  EXPECT_GT(held.sim_time_s(), 0.0);
  const v1::PoseResult& missed = response.results(1);
  EXPECT_FALSE(missed.stable());
  EXPECT_THAT(missed.reason(), HasSubstr("lost contact"));

  // The displacement criterion through SimConfig.
  request.mutable_config()->set_criterion(v1::STABILITY_CRITERION_DISPLACEMENT);
  response.Clear();
  ASSERT_TRUE(Call(request, &response).ok());
  EXPECT_TRUE(response.results(0).stable());
  EXPECT_THAT(response.results(1).reason(), HasSubstr("moved more than 2.0 cm"));

  // Metrics: four poses so far, two stable.
  auto metrics =
      testing::HttpGet("http://127.0.0.1:" + std::to_string(process_->metrics_port()) + "/metrics");
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_THAT(*metrics, HasSubstr("negrasp_physics_poses_validated_total 4"));
  EXPECT_THAT(*metrics, HasSubstr("negrasp_physics_stable_poses_total 2"));
  EXPECT_THAT(*metrics, HasSubstr("negrasp_physics_stable_share 0.5"));
  EXPECT_THAT(*metrics, HasSubstr("negrasp_physics_simulation_seconds_count 4"));
  EXPECT_EQ(process_->Terminate(), 0);
}

TEST_F(PhysicsServiceTest, BadInputIsInvalidArgumentNamingTheField) {
  const auto grasp = physics::testing::PowerGraspOnCylinder(0.02, 0.16);
  struct Case {
    const char* name;
    std::function<void(v1::ValidateRequest*)> edit;
    const char* field;
  };
  const std::vector<Case> cases = {
      {"short joints",
       [](v1::ValidateRequest* r) { r->mutable_poses(0)->mutable_joints()->RemoveLast(); },
       "poses[0].joints must have 22 values, got 21"},
      {"long translation", [](v1::ValidateRequest* r) { r->mutable_poses(0)->add_translation(0); },
       "poses[0].translation"},
      {"huge vertex",
       [](v1::ValidateRequest* r) { r->mutable_object()->mutable_mesh()->set_vertices(4, 1e30f); },
       "object.mesh.vertices[4]: 1e+30 m is beyond +-10 m"},
      {"too many poses",
       [](v1::ValidateRequest* r) {
         for (int i = 0; i < 64; ++i) *r->add_poses() = r->poses(0);
       },
       "poses has 65 entries"},
      {"partial vertex",
       [](v1::ValidateRequest* r) { r->mutable_object()->mutable_mesh()->add_vertices(0); },
       "object.mesh.vertices"},
      {"index range",
       [](v1::ValidateRequest* r) {
         r->mutable_object()->mutable_mesh()->set_triangles(4, 1u << 30);
       },
       "object.mesh.triangles[4]"},
      {"no mesh", [](v1::ValidateRequest* r) { r->mutable_object()->clear_mesh(); },
       "object.mesh.vertices is empty"},
      {"negative friction", [](v1::ValidateRequest* r) { r->mutable_config()->set_friction(-1); },
       "config.friction"},
  };
  for (const Case& c : cases) {
    v1::ValidateRequest request;
    AddMesh(grasp.object, request.mutable_object()->mutable_mesh());
    AddPose(grasp.pose, &request);
    c.edit(&request);
    v1::ValidateResponse response;
    grpc::Status s = Call(request, &response);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.name;
    EXPECT_THAT(s.error_message(), HasSubstr(c.field)) << c.name;
  }
  // Health is SERVING for the named service.
  auto health = grpc::health::v1::Health::NewStub(channel_);
  grpc::ClientContext ctx;
  grpc::health::v1::HealthCheckRequest hreq;
  hreq.set_service("negrasp.v1.PhysicsValidator");
  grpc::health::v1::HealthCheckResponse hres;
  ASSERT_TRUE(health->Check(&ctx, hreq, &hres).ok());
  EXPECT_EQ(hres.status(), grpc::health::v1::HealthCheckResponse::SERVING);
}

// A batch from data with soft joint limits: one pose out of limits, one valid, one NaN. Each
// gets its own status; only the bad ones fail, and clamp_to_limits simulates the first.
TEST_F(PhysicsServiceTest, MixedBatchReportsAStatusPerPose) {
  const auto grasp = physics::testing::PowerGraspOnCylinder(0.02, 0.16);
  v1::ValidateRequest request;
  AddMesh(grasp.object, request.mutable_object()->mutable_mesh());
  AddPose(grasp.pose, &request);
  AddPose(grasp.pose, &request);
  AddPose(grasp.pose, &request);
  request.mutable_poses(0)->set_joints(18, 2.0f);  // THJ3, limits [0, 1.222]
  request.mutable_poses(2)->set_axis_angle(2, std::nanf(""));
  v1::ValidateResponse response;
  grpc::Status s = Call(request, &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  ASSERT_EQ(response.results_size(), 3);
  EXPECT_EQ(response.results(0).code(), static_cast<int>(grpc::StatusCode::INVALID_ARGUMENT));
  EXPECT_THAT(response.results(0).error(), HasSubstr("poses[0].joints[18] (THJ3) = 2.0000 rad"));
  EXPECT_EQ(response.results(0).directions_size(), 0);
  EXPECT_EQ(response.results(1).code(), 0) << response.results(1).error();
  EXPECT_TRUE(response.results(1).stable()) << response.results(1).reason();
  EXPECT_EQ(response.results(1).directions_size(), 6);
  EXPECT_EQ(response.results(2).code(), static_cast<int>(grpc::StatusCode::INVALID_ARGUMENT));
  EXPECT_THAT(response.results(2).error(), HasSubstr("poses[2].axis_angle[2] is not finite"));

  request.set_clamp_to_limits(true);
  response.Clear();
  s = Call(request, &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  ASSERT_EQ(response.results_size(), 3);
  EXPECT_EQ(response.results(0).code(), 0) << response.results(0).error();
  EXPECT_EQ(response.results(0).directions_size(), 6);
  EXPECT_THAT(response.results(0).clamped_joints(), ::testing::ElementsAre(18));
  EXPECT_EQ(response.results(1).clamped_joints_size(), 0);
  EXPECT_EQ(response.results(2).code(), static_cast<int>(grpc::StatusCode::INVALID_ARGUMENT));
}

}  // namespace
}  // namespace negrasp
