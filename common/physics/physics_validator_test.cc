#include "common/physics/physics_validator.h"

#include <cmath>
#include <limits>
#include <vector>

#include "common/geometry/primitives.h"
#include "common/hand/shadow_hand.h"
#include "common/physics/testing/grasp_fixtures.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::physics {
namespace {

using testing::CylinderGrasp;
using ::testing::HasSubstr;

constexpr double kRadius = 0.02, kHeight = 0.16;

// The fixtures search joint angles with FK; build them once per test binary.
const CylinderGrasp& Power() {
  static const CylinderGrasp* g =
      new CylinderGrasp(testing::PowerGraspOnCylinder(kRadius, kHeight));
  return *g;
}
const CylinderGrasp& Pinch() {
  static const CylinderGrasp* g = new CylinderGrasp(testing::TwoFingerPinch(0.02, 0.16));
  return *g;
}

class PhysicsValidatorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    OdeValidatorOptions options;
    options.num_threads = 2;
    validator_ = NewOdePhysicsValidator(options).release();
  }
  static void TearDownTestSuite() {
    delete validator_;
    validator_ = nullptr;
  }

  static PoseResult ValidateOne(const geometry::TriangleMesh& mesh, const GraspPose& pose,
                                const SimConfig& config = {}) {
    auto results = validator_->Validate(mesh, {pose}, config);
    EXPECT_TRUE(results.ok()) << results.status();
    if (!results.ok() || results->size() != 1) return PoseResult{};
    return (*results)[0];
  }

  static PhysicsValidator* validator_;
};
PhysicsValidator* PhysicsValidatorTest::validator_ = nullptr;

std::string Describe(const PoseResult& r) {
  std::string s = "stable=" + std::to_string(r.stable) +
                  " pen=" + std::to_string(r.max_penetration_m) + " reason='" + r.reason + "'";
  for (const DirectionResult& d : r.directions) {
    s += "\n  g=(" + std::to_string(d.gravity.x()) + "," + std::to_string(d.gravity.y()) + "," +
         std::to_string(d.gravity.z()) + ") disp=" + std::to_string(d.displacement_m) +
         " rot=" + std::to_string(d.rotation_rad) + " contacts=" + std::to_string(d.contact_count) +
         " held=" + std::to_string(d.held) + " substeps=" + std::to_string(d.substeps_simulated) +
         " " + d.failure;
  }
  return s;
}

TEST_F(PhysicsValidatorTest, FixturePowerGraspTouchesManyLinks) {
  EXPECT_GE(Power().links_in_contact, 8);
  // Index finger and thumb only.
  EXPECT_GE(Pinch().links_in_contact, 2);
  EXPECT_LE(Pinch().links_in_contact, 6);
}

TEST_F(PhysicsValidatorTest, PowerGraspAroundCylinderIsStable) {
  const PoseResult r = ValidateOne(Power().object, Power().pose);
  EXPECT_TRUE(r.stable) << Describe(r);
  EXPECT_EQ(r.directions_held, 6) << Describe(r);
  EXPECT_LT(r.max_penetration_m, kPenetrationThreshold_m);
  EXPECT_EQ(r.reason, "");
  for (const DirectionResult& d : r.directions) {
    EXPECT_GT(d.contact_count, 0);
    EXPECT_LT(d.displacement_m, 0.02) << Describe(r);
  }
  EXPECT_GT(r.sim_time_s, 0.0);
}

TEST_F(PhysicsValidatorTest, PowerGraspAlsoPassesTheDisplacementCriterion) {
  SimConfig config;
  config.criterion = StabilityCriterion::kDisplacement;
  const PoseResult r = ValidateOne(Power().object, Power().pose, config);
  EXPECT_TRUE(r.stable) << Describe(r);
}

// The hand opened (joints zero) and backed 5 cm away along the palm normal.
GraspPose OpenedAway() {
  testing::CylinderGrasp g = Power();
  g.pose = testing::Opened(g.pose);
  return testing::MovedAway(g, 0.05);
}

TEST_F(PhysicsValidatorTest, TheSqueezeIsWhatHoldsTheObject) {
  // The fixture stops 0.5 mm short of the surface; without the squeeze nothing presses.
  SimConfig no_squeeze;
  no_squeeze.squeeze_depth_m = 0;
  const PoseResult r = ValidateOne(Power().object, Power().pose, no_squeeze);
  EXPECT_FALSE(r.stable) << Describe(r);
  EXPECT_LT(r.directions_held, 6);
}

TEST_F(PhysicsValidatorTest, HandOpenedAndMovedAwayIsNotStable) {
  const PoseResult r = ValidateOne(Power().object, OpenedAway());
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.directions_held, 0) << Describe(r);
  EXPECT_THAT(r.reason, HasSubstr("lost contact under +x, -x, +y, -y, +z, -z"));
  for (const DirectionResult& d : r.directions) {
    EXPECT_EQ(d.contact_count, 0);
    // Free fall for 1.67 s is 13.6 m; towards the palm it first bounces off the
    // open hand.
    EXPECT_GT(d.displacement_m, 1.0);
  }
  EXPECT_EQ(r.max_penetration_m, 0.0);
}

TEST_F(PhysicsValidatorTest, OpenedHandIsNotStable) {
  const PoseResult r = ValidateOne(Power().object, testing::Opened(Power().pose));
  EXPECT_FALSE(r.stable) << Describe(r);
  EXPECT_LT(r.directions_held, 6) << Describe(r);
  EXPECT_THAT(r.reason, HasSubstr("lost contact"));
}

TEST_F(PhysicsValidatorTest, PoseDeepInsideTheObjectIsFlaggedByPenetration) {
  // The grasp pushed along the palm normal until the palm's centre plane meets
  // the axis.
  const GraspPose inside = testing::MovedAway(Power(), -(kRadius + 0.0111));
  const PoseResult r = ValidateOne(Power().object, inside);
  EXPECT_FALSE(r.stable);
  EXPECT_GT(r.max_penetration_m, 0.005) << Describe(r);
  EXPECT_THAT(r.reason, HasSubstr("penetration"));
  EXPECT_GE(r.deepest_link, 0);
}

TEST_F(PhysicsValidatorTest, GravityDirectionMattersPinchHoldsFewerDirections) {
  ASSERT_LE(Pinch().links_in_contact, 6);
  SimConfig config;
  config.criterion = StabilityCriterion::kDisplacement;
  const PoseResult pinch = ValidateOne(Pinch().object, Pinch().pose, config);
  const PoseResult power = ValidateOne(Power().object, Power().pose, config);
  EXPECT_EQ(power.directions_held, 6) << Describe(power);
  EXPECT_LT(pinch.directions_held, power.directions_held) << Describe(pinch);
  EXPECT_FALSE(pinch.stable);
  // The directions differ from each other: at least one held or at least the
  // displacements are not all equal (the outcome depends on where gravity
  // points).
  double lo = 1e30, hi = 0;
  for (const DirectionResult& d : pinch.directions) {
    lo = std::min(lo, d.displacement_m);
    hi = std::max(hi, d.displacement_m);
  }
  EXPECT_GT(hi - lo, 0.01) << Describe(pinch);
}

TEST_F(PhysicsValidatorTest, ResultsAreDeterministicAcrossRunsAndThreadCounts) {
  const std::vector<GraspPose> poses = {Power().pose, testing::Opened(Power().pose), OpenedAway(),
                                        Power().pose};
  auto a = validator_->Validate(Power().object, poses, {});
  auto b = validator_->Validate(Power().object, poses, {});
  OdeValidatorOptions one_thread;
  one_thread.num_threads = 1;
  auto single = NewOdePhysicsValidator(one_thread);
  auto c = single->Validate(Power().object, poses, {});
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  for (size_t i = 0; i < poses.size(); ++i) {
    for (const auto* other : {&*b, &*c}) {
      EXPECT_EQ((*a)[i].stable, (*other)[i].stable);
      EXPECT_EQ((*a)[i].max_penetration_m, (*other)[i].max_penetration_m);
      for (int d = 0; d < kNumDirections; ++d) {
        EXPECT_EQ((*a)[i].directions[d].displacement_m, (*other)[i].directions[d].displacement_m)
            << "pose " << i << " direction " << d;
        EXPECT_EQ((*a)[i].directions[d].rotation_rad, (*other)[i].directions[d].rotation_rad);
        EXPECT_EQ((*a)[i].directions[d].contact_count, (*other)[i].directions[d].contact_count);
      }
    }
  }
  // Poses 0 and 3 are the same grasp in one batch: same result.
  for (int d = 0; d < kNumDirections; ++d) {
    EXPECT_EQ((*a)[0].directions[d].displacement_m, (*a)[3].directions[d].displacement_m);
  }
}

TEST_F(PhysicsValidatorTest, TheFallingClearExitDoesNotChangeTheOutcome) {
  SimConfig full;
  full.early_exit = false;
  const std::vector<GraspPose> poses = {Power().pose, OpenedAway()};
  auto fast = validator_->Validate(Power().object, poses, {});
  auto slow = validator_->Validate(Power().object, poses, full);
  ASSERT_TRUE(fast.ok() && slow.ok());
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ((*fast)[i].stable, (*slow)[i].stable);
    for (int d = 0; d < kNumDirections; ++d) {
      const DirectionResult& f = (*fast)[i].directions[d];
      const DirectionResult& s = (*slow)[i].directions[d];
      EXPECT_EQ(f.held, s.held) << i << " " << d;
      EXPECT_EQ(s.substeps_simulated, kStepsPerDirection * kSubsteps);
      // The free-fall extrapolation is exact up to rounding.
      EXPECT_NEAR(f.displacement_m, s.displacement_m, 1e-6 * s.displacement_m) << i << " " << d;
    }
  }
  for (int d = 0; d < kNumDirections; ++d) {
    // The held grasp never falls clear: it runs the full length, bit for bit the same run.
    EXPECT_EQ((*fast)[0].directions[d].substeps_simulated, kStepsPerDirection * kSubsteps);
    EXPECT_EQ((*fast)[0].directions[d].displacement_m, (*slow)[0].directions[d].displacement_m);
    // The open hand lets the object fall clear, and the exit stops the run.
    EXPECT_LT((*fast)[1].directions[d].substeps_simulated, kStepsPerDirection * kSubsteps) << d;
  }
}

TEST_F(PhysicsValidatorTest, TheOptInRestExitStopsAHeldGraspEarly) {
  // The at-rest exit (off by default, protocol.h) on a grasp that clearly holds and one that
  // clearly falls: the same verdicts as the full run, the held one after 1/3 s per direction.
  SimConfig rest;
  rest.rest_exit = true;
  SimConfig full = rest;
  full.early_exit = false;  // no exit at all, rest_exit notwithstanding
  const std::vector<GraspPose> poses = {Power().pose, OpenedAway()};
  auto fast = validator_->Validate(Power().object, poses, rest);
  auto slow = validator_->Validate(Power().object, poses, full);
  ASSERT_TRUE(fast.ok() && slow.ok());
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ((*fast)[i].stable, (*slow)[i].stable) << Describe((*fast)[i]);
    for (int d = 0; d < kNumDirections; ++d) {
      EXPECT_EQ((*fast)[i].directions[d].held, (*slow)[i].directions[d].held) << i << " " << d;
    }
  }
  EXPECT_TRUE((*fast)[0].stable);
  for (int d = 0; d < kNumDirections; ++d) {
    const DirectionResult& f = (*fast)[0].directions[d];
    EXPECT_EQ(f.substeps_simulated, 2 * kRestWindowSubsteps) << Describe((*fast)[0]);
    EXPECT_EQ((*slow)[0].directions[d].substeps_simulated, kStepsPerDirection * kSubsteps);
    // Stopped within creeping distance of the full run.
    EXPECT_NEAR(f.displacement_m, (*slow)[0].directions[d].displacement_m, 1e-3);
  }
}

TEST_F(PhysicsValidatorTest, BatchKeepsOrder) {
  const std::vector<GraspPose> poses = {OpenedAway(), Power().pose, OpenedAway()};
  auto r = validator_->Validate(Power().object, poses, {});
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->size(), 3u);
  EXPECT_FALSE((*r)[0].stable);
  EXPECT_TRUE((*r)[1].stable) << Describe((*r)[1]);
  EXPECT_FALSE((*r)[2].stable);
}

TEST_F(PhysicsValidatorTest, EmptyPoseListGivesEmptyResult) {
  auto r = validator_->Validate(Power().object, {}, {});
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->empty());
}

TEST_F(PhysicsValidatorTest, BlowUpIsReportedNotCrashed) {
  // Absurd contact stiffness and a hand buried in the object: the object is
  // shot out.
  SimConfig config;
  config.contact_stiffness_N_m = 1e12;
  config.contact_damping_N_s_m = 0;
  const GraspPose inside = testing::MovedAway(Power(), -(kRadius + 0.0111));
  const PoseResult r = ValidateOne(Power().object, inside, config);
  EXPECT_FALSE(r.stable);
  EXPECT_FALSE(r.reason.empty());
  for (const DirectionResult& d : r.directions) {
    if (!d.held) {
      EXPECT_FALSE(d.failure.empty());
    }
  }
}

TEST_F(PhysicsValidatorTest, ValidateGraspsLibraryCall) {
  auto r = ValidateGrasps(Power().object, {Power().pose});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_TRUE((*r)[0].stable);
}

// ---- Bad input: INVALID_ARGUMENT naming the field ----

void ExpectInvalid(const absl::Status& s, const std::string& field) {
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
  EXPECT_THAT(std::string(s.message()), HasSubstr(field));
}

TEST_F(PhysicsValidatorTest, RejectsDegenerateMeshes) {
  const GraspPose pose = Power().pose;
  geometry::TriangleMesh no_triangles = Power().object;
  no_triangles.triangles.clear();
  ExpectInvalid(validator_->Validate(no_triangles, {pose}, {}).status(),
                "object.mesh.triangles is empty");

  geometry::TriangleMesh no_vertices;
  ExpectInvalid(validator_->Validate(no_vertices, {pose}, {}).status(),
                "object.mesh.vertices is empty");

  geometry::TriangleMesh flat = Power().object;
  for (auto& v : flat.vertices) v = Eigen::Vector3f(0.01f, 0.02f, 0.03f);
  ExpectInvalid(validator_->Validate(flat, {pose}, {}).status(), "zero surface area");

  geometry::TriangleMesh nan = Power().object;
  nan.vertices[5].y() = std::numeric_limits<float>::quiet_NaN();
  ExpectInvalid(validator_->Validate(nan, {pose}, {}).status(), "object.mesh.vertices[5]");

  geometry::TriangleMesh bad_index = Power().object;
  bad_index.triangles[2][1] = static_cast<int>(bad_index.vertices.size());
  ExpectInvalid(validator_->Validate(bad_index, {pose}, {}).status(), "object.mesh.triangles[7]");
}

TEST_F(PhysicsValidatorTest, RejectsBadPoses) {
  const auto& mesh = Power().object;
  GraspPose nan_t = Power().pose;
  nan_t[1] = std::numeric_limits<double>::infinity();
  ExpectInvalid(validator_->Validate(mesh, {Power().pose, nan_t}, {}).status(),
                "poses[1].translation[1]");

  GraspPose nan_r = Power().pose;
  nan_r[4] = std::nan("");
  ExpectInvalid(validator_->Validate(mesh, {nan_r}, {}).status(), "poses[0].axis_angle[1]");

  GraspPose beyond = Power().pose;
  beyond[hand::kJointOffset + 1] = 1.571 + 0.1;  // FFJ2
  ExpectInvalid(validator_->Validate(mesh, {beyond}, {}).status(), "poses[0].joints[1] (FFJ2)");

  GraspPose nan_j = Power().pose;
  nan_j[hand::kJointOffset + 21] = std::nan("");
  ExpectInvalid(validator_->Validate(mesh, {nan_j}, {}).status(), "poses[0].joints[21]");

  // Within the tolerance: accepted (clamped).
  GraspPose slightly = Power().pose;
  slightly[hand::kJointOffset + 1] = 1.571 + 0.5 * kJointLimitTolerance_rad;
  EXPECT_TRUE(validator_->Validate(mesh, {slightly}, {}).ok());

  std::vector<GraspPose> many(kMaxPosesPerCall + 1, Power().pose);
  ExpectInvalid(validator_->Validate(mesh, many, {}).status(), "poses has 65 entries");
}

TEST_F(PhysicsValidatorTest, RejectsBadConfig) {
  SimConfig config;
  config.steps = 0;
  ExpectInvalid(validator_->Validate(Power().object, {Power().pose}, config).status(),
                "config.steps");
  config = SimConfig{};
  config.time_step_s = -1;
  ExpectInvalid(validator_->Validate(Power().object, {Power().pose}, config).status(),
                "config.time_step_s");
  config = SimConfig{};
  config.friction = std::nan("");
  ExpectInvalid(validator_->Validate(Power().object, {Power().pose}, config).status(),
                "config.friction");
}

TEST_F(PhysicsValidatorTest, OpenAndFlatMeshesAreSimulatedNotRejected) {
  // Half the triangles dropped: not closed, so the mass falls back to the bounding box.
  geometry::TriangleMesh open = Power().object;
  open.triangles.resize(open.triangles.size() / 2);
  auto r = validator_->Validate(open, {Power().pose, OpenedAway()}, {});
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_FALSE((*r)[1].stable);
  // A single flat square (area but no volume).
  geometry::TriangleMesh square;
  square.vertices = {
      {-0.05f, -0.05f, 0}, {0.05f, -0.05f, 0}, {0.05f, 0.05f, 0}, {-0.05f, 0.05f, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  auto f = validator_->Validate(square, {OpenedAway()}, {});
  ASSERT_TRUE(f.ok()) << f.status();
  EXPECT_FALSE((*f)[0].stable);
}

TEST_F(PhysicsValidatorTest, InsideOutMeshGivesTheSameResult) {
  geometry::TriangleMesh flipped = Power().object;
  geometry::FlipWinding(&flipped);
  const PoseResult a = ValidateOne(Power().object, Power().pose);
  const PoseResult b = ValidateOne(flipped, Power().pose);
  EXPECT_EQ(a.stable, b.stable);
  EXPECT_EQ(a.directions_held, b.directions_held);
}

}  // namespace
}  // namespace negrasp::physics
