// Integration tests of issue 20's holes in input and output checking, over the real binaries:
// coordinates around 1e30 (answered OK with a NaN pose before), a mesh written in millimetres
// (grasped as a 60 m object before), and results that must never carry a NaN or infinity. Each
// is answered INVALID_ARGUMENT or INTERNAL, never OK with bad numbers; the workers that accept
// objects directly (sampler, physics) refuse the same coordinates.
#include <grpcpp/grpcpp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "negrasp/v1/gateway.grpc.pb.h"
#include "negrasp/v1/physics.grpc.pb.h"
#include "negrasp/v1/sampler.grpc.pb.h"
#include "tests/integration/cluster_suite.h"

namespace negrasp {
namespace {

using ::testing::HasSubstr;

// A closed cube of side `side_m` centred at `centre_m` on every axis (12 triangles).
v1::Mesh Cube(float side_m, float centre_m = 0.f) {
  v1::Mesh mesh;
  for (int c = 0; c < 8; ++c) {
    for (int k = 0; k < 3; ++k)
      mesh.add_vertices(centre_m + ((c >> k) & 1 ? 0.5f : -0.5f) * side_m);
  }
  const uint32_t faces[] = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                            2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  for (uint32_t i : faces) mesh.add_triangles(i);
  return mesh;
}

bool AllFinite(const v1::GraspResponse& r) {
  auto finite = [](const google::protobuf::RepeatedField<float>& v) {
    for (float x : v) {
      if (!std::isfinite(x)) return false;
    }
    return true;
  };
  bool ok =
      finite(r.pose().translation()) && finite(r.pose().axis_angle()) && finite(r.pose().joints());
  for (const auto& c : r.contacts()) ok = ok && finite(c.xyz()) && std::isfinite(c.occupancy());
  return ok;
}

class ObjectChecksTest : public testing::ClusterSuite {
 protected:
  static grpc::Status Grasp(const v1::GraspRequest& request, v1::GraspResponse* response) {
    auto stub = cluster_->GatewayStub();
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    return stub->Grasp(&ctx, request, response);
  }

  // The mug request with `mesh` as the object (points sampled from it by the gateway).
  static v1::GraspRequest WithMesh(const v1::Mesh& mesh) {
    v1::GraspRequest r = testing::LocalCluster::MugRequest(/*particles=*/4, /*steps=*/5);
    *r.mutable_object()->mutable_mesh() = mesh;
    return r;
  }
};

TEST_F(ObjectChecksTest, HugeCoordinatesAreInvalidEverywhere) {
  v1::GraspResponse response;
  grpc::Status s = Grasp(WithMesh(Cube(0.06f, 1e30f)), &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_THAT(s.error_message(), HasSubstr("object.mesh.vertices"));

  v1::GraspRequest points = testing::LocalCluster::MugRequest(4, 5);
  for (int i = 0; i < 300; ++i) points.mutable_object()->mutable_points()->add_xyz(1e30f * (i % 7));
  s = Grasp(points, &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_THAT(s.error_message(), HasSubstr("object.points.xyz"));

  // The sampler called directly: its own bound.
  auto sampler = v1::GraspSampler::NewStub(testing::ChannelTo(cluster_->sampler()));
  v1::SampleRequest sample;
  sample.set_prompt_a("Grasp the mug by the body");
  *sample.mutable_points() = points.object().points();
  v1::SampleResponse sampled;
  grpc::ClientContext sample_ctx;
  s = sampler->Sample(&sample_ctx, sample, &sampled);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_THAT(s.error_message(), HasSubstr("points.xyz[1]: 1e+30 m is beyond +-10 m"));

  // Physics called directly.
  auto physics = v1::PhysicsValidator::NewStub(testing::ChannelTo(cluster_->physics()));
  v1::ValidateRequest validate;
  *validate.mutable_object()->mutable_mesh() = Cube(0.06f, 1e30f);
  v1::ValidateResponse validated;
  grpc::ClientContext physics_ctx;
  s = physics->Validate(&physics_ctx, validate, &validated);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_THAT(s.error_message(), HasSubstr("object.mesh.vertices[0]: 1e+30 m is beyond"));
}

TEST_F(ObjectChecksTest, MillimetreMeshIsInvalidAndNamed) {
  v1::GraspResponse response;
  const grpc::Status s = Grasp(WithMesh(Cube(60.f)), &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_THAT(s.error_message(),
              HasSubstr("object.mesh.vertices: extent 60 m: is the mesh in millimetres? scale by "
                        "0.001"));
  // The same cube in metres is grasped, with finite numbers.
  response.Clear();
  const grpc::Status metres = Grasp(WithMesh(Cube(0.06f)), &response);
  ASSERT_TRUE(metres.ok()) << metres.error_message();
  EXPECT_TRUE(AllFinite(response));
}

// Knobs that pass validation but push the arithmetic to its edge: every answer is a grasp with
// finite numbers or an error, never OK with a NaN; each INTERNAL is counted where it was caught.
TEST_F(ObjectChecksTest, NoNonFiniteResultLeavesAsOk) {
  const float kHuge = std::numeric_limits<float>::max();
  const std::vector<std::function<void(v1::SteeringConfig*)>> edits = {
      [&](v1::SteeringConfig* s) { s->set_guidance_weight(kHuge); },
      [&](v1::SteeringConfig* s) {  // the same without refinement, which checks its input
        s->set_guidance_weight(kHuge);
        s->mutable_refine()->set_mode(v1::REFINE_MODE_OFF);
      },
      [&](v1::SteeringConfig* s) { s->set_lambda(kHuge); },
      [&](v1::SteeringConfig* s) { s->set_churn_eta(kHuge); },
      [&](v1::SteeringConfig* s) { s->set_gate_m(kHuge); },
      [&](v1::SteeringConfig* s) {
        s->set_tau_m(kHuge);
        s->set_delta_m(kHuge);
      },
  };
  int internal = 0;
  for (size_t i = 0; i < edits.size(); ++i) {
    v1::GraspRequest request = testing::LocalCluster::MugRequest(4, 5);
    request.set_request_id(absl::StrCat("edge-", i));
    edits[i](request.mutable_steering());
    v1::GraspResponse response;
    const grpc::Status s = Grasp(request, &response);
    std::printf("edge case %zu: %s %s\n", i, s.ok() ? "OK" : "error",
                s.error_message().substr(0, 160).c_str());
    if (s.ok()) {
      EXPECT_TRUE(AllFinite(response)) << "case " << i << ": OK with a non-finite number";
      continue;
    }
    EXPECT_THAT(s.error_code(),
                ::testing::AnyOf(grpc::StatusCode::INVALID_ARGUMENT, grpc::StatusCode::INTERNAL))
        << "case " << i << ": " << s.error_message();
    if (s.error_code() == grpc::StatusCode::INTERNAL) {
      ++internal;
      // Logged by the gateway with the caller's request id.
      EXPECT_THAT(cluster_->gateway().ReadLog(),
                  HasSubstr(absl::StrCat("\"request_id\":\"edge-", i, "\"")));
    }
  }
  // Every INTERNAL was a refused non-finite result, counted at the gateway whichever service
  // caught it (guidance_weight at FLT_MAX without refinement reached the sampler's output check
  // until steering_config.h bounded it; it is INVALID_ARGUMENT now).
  EXPECT_EQ(testing::ScrapeSample(cluster_->gateway(), "negrasp_gateway_nonfinite_results_total"),
            internal);
  EXPECT_LE(testing::ScrapeSample(cluster_->sampler(), "negrasp_sampler_nonfinite_outputs_total"),
            internal);
}

}  // namespace
}  // namespace negrasp
