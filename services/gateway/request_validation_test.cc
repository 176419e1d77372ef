#include "services/gateway/request_validation.h"

#include <cmath>
#include <limits>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::gateway {
namespace {

using ::testing::HasSubstr;

v1::GraspRequest GoodRequest() {
  v1::GraspRequest r;
  r.set_instruction("Grasp the mug by the body but never touch the handle");
  r.mutable_object()->set_category("mug");
  for (int i = 0; i < 30; ++i) r.mutable_object()->mutable_points()->add_xyz(0.01f * i);
  return r;
}

void ExpectInvalid(const v1::GraspRequest& r, const std::string& field) {
  absl::Status s = ValidateGraspRequest(r);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
  EXPECT_THAT(std::string(s.message()), HasSubstr(field));
}

TEST(RequestValidationTest, AcceptsGoodRequest) {
  EXPECT_TRUE(ValidateGraspRequest(GoodRequest()).ok());
}

TEST(RequestValidationTest, RejectsNanCoordinates) {
  auto r = GoodRequest();
  r.mutable_object()->mutable_points()->set_xyz(4, std::nanf(""));
  ExpectInvalid(r, "object.points.xyz[4]: not finite");
  r = GoodRequest();
  r.mutable_object()->mutable_points()->set_xyz(0, std::numeric_limits<float>::infinity());
  ExpectInvalid(r, "object.points.xyz[0]");
}

// A 60 mm cube written in millimetres (corners at +-30): grasped as a 60 m object before.
TEST(RequestValidationTest, RejectsMillimetreMeshNamingTheUnit) {
  auto r = GoodRequest();
  r.mutable_object()->clear_points();
  v1::Mesh* mesh = r.mutable_object()->mutable_mesh();
  for (int c = 0; c < 8; ++c) {
    for (int k = 0; k < 3; ++k) mesh->add_vertices((c >> k) & 1 ? 30.f : -30.f);
  }
  for (uint32_t i : {0u, 1u, 2u}) mesh->add_triangles(i);
  ExpectInvalid(r, "object.mesh.vertices: extent 60 m: is the mesh in millimetres? scale by 0.001");
  for (int i = 0; i < mesh->vertices_size(); ++i) mesh->set_vertices(i, mesh->vertices(i) * 1e-3f);
  EXPECT_TRUE(ValidateGraspRequest(r).ok()) << ValidateGraspRequest(r);
}

// Coordinates around 1e30 returned OK with a NaN pose before.
TEST(RequestValidationTest, RejectsHugeAndFarCoordinates) {
  auto r = GoodRequest();
  for (int i = 0; i < r.object().points().xyz_size(); ++i) {
    r.mutable_object()->mutable_points()->set_xyz(i, 1e30f * (1 + i));
  }
  ExpectInvalid(r, "object.points.xyz: extent");
  r = GoodRequest();
  // A 27 cm object 50 m from the origin: the right size, the wrong frame.
  for (int i = 0; i < r.object().points().xyz_size(); i += 3) {
    r.mutable_object()->mutable_points()->set_xyz(i, r.object().points().xyz(i) + 50.f);
  }
  ExpectInvalid(r, "object.points.xyz[0]: 50 m is beyond +-10 m");
  r = GoodRequest();
  for (int i = 0; i < r.object().points().xyz_size(); ++i) {
    r.mutable_object()->mutable_points()->set_xyz(i, 1e-5f * i);
  }
  ExpectInvalid(r, "object.points.xyz: extent 0.00027 m, but a ShadowHand grasps objects 0.01");
}

TEST(RequestValidationTest, RejectsBadShapes) {
  auto r = GoodRequest();
  r.mutable_object()->mutable_points()->add_xyz(1.f);
  ExpectInvalid(r, "object.points.xyz: length 31 is not a multiple of 3");
  r = GoodRequest();
  r.mutable_object()->mutable_points()->add_normals(0.f);
  ExpectInvalid(r, "object.points.normals");
  r = GoodRequest();
  r.mutable_object()->mutable_mesh()->add_vertices(0);
  r.mutable_object()->mutable_mesh()->add_vertices(0);
  r.mutable_object()->mutable_mesh()->add_vertices(0);
  for (int i = 0; i < 3; ++i) r.mutable_object()->mutable_mesh()->add_triangles(i);
  ExpectInvalid(r, "object.mesh.triangles[1]: index 1 >= vertex count 1");
}

TEST(RequestValidationTest, RejectsEmptyAndHostileInstruction) {
  auto r = GoodRequest();
  r.set_instruction("");
  ExpectInvalid(r, "instruction: empty");
  r.set_instruction("   ");
  ExpectInvalid(r, "instruction: only whitespace");
  r.set_instruction(std::string(1001, 'a'));
  ExpectInvalid(r, "instruction: longer than 1000");
  r.set_instruction("grasp\x01 it");
  ExpectInvalid(r, "instruction: control character");
}

TEST(RequestValidationTest, RejectsTooManyPoints) {
  auto r = GoodRequest();
  r.mutable_object()->mutable_points()->Clear();
  for (int i = 0; i < 3 * (kMaxPoints + 1); ++i) r.mutable_object()->mutable_points()->add_xyz(0);
  ExpectInvalid(r, "exceed the limit of 20000");
}

TEST(RequestValidationTest, RejectsSteeringOutOfRange) {
  auto r = GoodRequest();
  r.mutable_steering()->set_num_particles(257);
  ExpectInvalid(r, "steering.num_particles");
  r = GoodRequest();
  r.mutable_steering()->set_churn_eta(-1);
  ExpectInvalid(r, "steering.churn_eta");
}

// N and S as the sampler will run them: zero takes the defaults (16 x 25), single runs one.
TEST(RequestValidationTest, LookaheadOverTheSizeLimitIsRefused) {
  auto r = GoodRequest();
  r.set_return_lookahead(true);
  EXPECT_TRUE(ValidateGraspRequest(r).ok());
  r.mutable_steering()->set_num_particles(256);
  r.mutable_steering()->set_num_steps(31);
  ExpectInvalid(r, "return_lookahead: N 256 x S 31 x 34 values exceed the limit of 262144");
  r.mutable_steering()->set_mode(v1::STEERING_MODE_SINGLE);
  EXPECT_TRUE(ValidateGraspRequest(r).ok());
  r.mutable_steering()->set_mode(v1::STEERING_MODE_FULL);
  r.mutable_steering()->set_num_steps(0);  // S 25
  EXPECT_TRUE(ValidateGraspRequest(r).ok());
  r.mutable_steering()->set_num_particles(0);  // N 16
  r.mutable_steering()->set_num_steps(200);
  EXPECT_TRUE(ValidateGraspRequest(r).ok());  // 108800 values
  r.set_return_lookahead(false);
  r.mutable_steering()->set_num_particles(256);
  EXPECT_TRUE(ValidateGraspRequest(r).ok()) << "the cap applies only when recording";
}

TEST(RequestValidationTest, RejectsWrongLengthPose) {
  v1::HandPose pose;
  for (int i = 0; i < 3; ++i) pose.add_translation(0);
  for (int i = 0; i < 3; ++i) pose.add_axis_angle(0);
  for (int i = 0; i < 21; ++i) pose.add_joints(0);
  absl::Status s = ValidateHandPose(pose, "pose");
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), HasSubstr("pose.joints: expected 22 values, got 21"));
}

TEST(RequestValidationTest, RejectsUnknownFields) {
  auto r = GoodRequest();
  r.GetReflection()->MutableUnknownFields(&r)->AddVarint(999, 1);
  ExpectInvalid(r, "unknown field number 999");
}

TEST(RequestValidationTest, RejectsLabelMismatch) {
  auto r = GoodRequest();
  r.mutable_object()->add_point_labels(0);
  ExpectInvalid(r, "object.point_labels: 1 labels for 10 points");
}

TEST(RequestValidationTest, GroundingBackendIsOneTheServiceHas) {
  auto r = GoodRequest();
  r.set_grounding_backend("find3d");
  ExpectInvalid(r, "grounding_backend: 'find3d' is not one of '', learned, labels, torchscript");
  r.set_grounding_backend("labels");
  ExpectInvalid(r, "grounding_backend: 'labels' needs object.point_labels");
  for (int i = 0; i < 10; ++i) r.mutable_object()->add_point_labels(0);
  r.mutable_object()->add_part_names("mug_body");
  EXPECT_TRUE(ValidateGraspRequest(r).ok()) << ValidateGraspRequest(r);
  r.set_grounding_backend("learned");
  EXPECT_TRUE(ValidateGraspRequest(r).ok()) << ValidateGraspRequest(r);
}

TEST(RequestValidationTest, ForbiddenRegionIsOneOfTheEnum) {
  auto r = GoodRequest();
  for (const v1::ForbiddenRegion region :
       {v1::FORBIDDEN_REGION_UNSPECIFIED, v1::FORBIDDEN_REGION_UNION,
        v1::FORBIDDEN_REGION_FIRST_PART}) {
    r.set_forbidden_region(region);
    EXPECT_TRUE(ValidateGraspRequest(r).ok()) << ValidateGraspRequest(r);
  }
  r.set_forbidden_region(static_cast<v1::ForbiddenRegion>(7));
  ExpectInvalid(r, "forbidden_region: unknown value 7");
}

}  // namespace
}  // namespace negrasp::gateway
