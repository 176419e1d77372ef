#include "common/convert/message_checks.h"

#include <cmath>
#include <limits>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::convert {
namespace {

using ::testing::HasSubstr;

// The 8 corners of an axis-aligned cube of side `side` centred at the origin, packed.
google::protobuf::RepeatedField<float> Cube(float side) {
  google::protobuf::RepeatedField<float> xyz;
  for (int c = 0; c < 8; ++c) {
    for (int k = 0; k < 3; ++k) xyz.Add(((c >> k) & 1 ? 0.5f : -0.5f) * side);
  }
  return xyz;
}

TEST(MessageChecksTest, ExtentIsTheLargestSide) {
  auto xyz = Cube(0.06f);
  xyz[0] = -0.1f;  // stretches x to 0.13 m
  EXPECT_NEAR(BoundingBoxExtent_m(xyz), 0.13, 1e-6);
  EXPECT_EQ(BoundingBoxExtent_m({}), 0.0);
}

TEST(MessageChecksTest, ExtentInRangePasses) {
  EXPECT_TRUE(CheckObjectExtent(Cube(0.06f), "object.mesh.vertices").ok());
  EXPECT_TRUE(CheckObjectExtent(Cube(0.01f), "object.mesh.vertices").ok());
  EXPECT_TRUE(CheckObjectExtent(Cube(1.0f), "object.mesh.vertices").ok());
}

TEST(MessageChecksTest, MillimetreMeshIsNamed) {
  const absl::Status s = CheckObjectExtent(Cube(103.9f), "object.mesh.vertices");
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(),
            "object.mesh.vertices: extent 103.9 m: is the mesh in millimetres? scale by 0.001 (a "
            "ShadowHand grasps objects 0.01 to 1 m across)");
  EXPECT_THAT(std::string(CheckObjectExtent(Cube(6.f), "object.points.xyz").message()),
              HasSubstr("extent 6 m: are the points in centimetres? scale by 0.01"));
}

TEST(MessageChecksTest, ExtentWithNoLikelyUnit) {
  EXPECT_EQ(
      CheckObjectExtent(Cube(2e30f), "object.points.xyz").message(),
      "object.points.xyz: extent 2e+30 m, but a ShadowHand grasps objects 0.01 to 1 m across");
  const absl::Status tiny = CheckObjectExtent(Cube(0.001f), "object.mesh.vertices");
  EXPECT_EQ(tiny.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(tiny.message()), HasSubstr("extent 0.001 m, but"));
}

TEST(MessageChecksTest, CoordinatesBeyondTheBoundAreNamed) {
  auto xyz = Cube(0.06f);
  EXPECT_TRUE(CheckObjectCoordinates(xyz, "points.xyz").ok());
  xyz[4] = 1e30f;
  EXPECT_EQ(CheckObjectCoordinates(xyz, "points.xyz").message(),
            "points.xyz[4]: 1e+30 m is beyond +-10 m (the object frame is centred on the "
            "object's bounding box)");
  xyz[4] = -10.5f;
  EXPECT_EQ(CheckObjectCoordinates(xyz, "points.xyz").code(), absl::StatusCode::kInvalidArgument);
  xyz[4] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(CheckObjectCoordinates(xyz, "points.xyz").message(), "points.xyz[4]: not finite");
}

TEST(MessageChecksTest, NonFiniteOutputsAreNamed) {
  v1::HandPose pose;
  for (int i = 0; i < 3; ++i) pose.add_translation(0.f);
  for (int i = 0; i < 3; ++i) pose.add_axis_angle(0.f);
  for (int i = 0; i < 22; ++i) pose.add_joints(0.f);
  EXPECT_TRUE(CheckFinite(pose, "pose").ok());
  pose.set_joints(5, std::nanf(""));
  const absl::Status s = CheckFinite(pose, "pose");
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(s.message(), "pose.joints[5]: nan");

  v1::ContactSlot contact;
  for (int i = 0; i < 3; ++i) contact.add_xyz(0.f);
  contact.set_occupancy(std::numeric_limits<float>::infinity());
  EXPECT_EQ(CheckFinite(contact, "contacts[2]").message(), "contacts[2].occupancy: inf");

  v1::PoseResult result;
  result.add_directions()->set_displacement_m(0.01f);
  EXPECT_TRUE(CheckFinite(result, "physics.result").ok());
  result.add_directions()->set_rotation_rad(-std::numeric_limits<float>::infinity());
  EXPECT_EQ(CheckFinite(result, "physics.result").message(),
            "physics.result.directions[1].rotation_rad: -inf");

  google::protobuf::RepeatedField<float> values;
  values.Add(0.5f);
  EXPECT_TRUE(CheckFinite(values, "lookahead.potential").ok());
  values.Add(std::nanf(""));
  EXPECT_EQ(CheckFinite(values, "lookahead.potential").message(), "lookahead.potential[1]: nan");
}

TEST(MessageChecksTest, LookaheadSizeIsCapped) {
  EXPECT_TRUE(CheckLookaheadSize(16, 25, "return_lookahead").ok());
  EXPECT_TRUE(CheckLookaheadSize(256, 30, "return_lookahead").ok());  // 261120 values
  const absl::Status s = CheckLookaheadSize(256, 31, "return_lookahead");
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(),
            "return_lookahead: N 256 x S 31 x 34 values exceed the limit of 262144; lower "
            "steering.num_particles or steering.num_steps");
}

}  // namespace
}  // namespace negrasp::convert
