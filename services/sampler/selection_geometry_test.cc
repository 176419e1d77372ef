// The final selection's geometry: the signed clearance is the metric's unsigned d(H, F) while
// the hand stays outside F, and minus the penetration depth once a point of F is inside it.
#include "services/sampler/selection_geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "common/hand/shadow_hand.h"
#include "gtest/gtest.h"

namespace negrasp::sampler {
namespace {

class SelectionGeometryTest : public ::testing::Test {
 protected:
  // The open hand at the origin (zero translation, rotation and joints).
  std::array<double, hand::kPoseDim> pose_{};
  const hand::ShadowHandModel& model_ = hand::ShadowHandModel::Default();

  // The midpoint of the first capsule's segment, in the object frame, and its radius.
  Eigen::Vector3f CapsuleMidpoint(double* radius_m) const {
    const auto links = model_.LinkTransformsEigen(pose_.data());
    for (const hand::CollisionShape& s : model_.CollisionShapes()) {
      if (s.type != hand::CollisionShape::Type::kCapsule) continue;
      *radius_m = s.radius_m;
      return (links[s.link] * Eigen::Vector3d(0, 0, 0.5 * s.length_m)).cast<float>();
    }
    ADD_FAILURE() << "the hand model has no capsule";
    return Eigen::Vector3f::Zero();
  }
};

TEST_F(SelectionGeometryTest, OutsideTheHandItIsTheUnsignedSurfaceDistance) {
  const Eigen::Vector3f far(0.3f, -0.2f, 0.25f);
  const geometry::PointKdTree forbidden(std::vector<Eigen::Vector3f>{far});
  float brute_force_m = std::numeric_limits<float>::infinity();
  for (const Eigen::Vector3d& h : model_.SurfacePointsEigen(pose_.data())) {
    brute_force_m = std::min(brute_force_m, (h.cast<float>() - far).norm());
  }
  ASSERT_GT(brute_force_m, 0.05f);
  EXPECT_NEAR(SignedForbiddenClearance(forbidden, pose_.data()), brute_force_m, 1e-6f);
}

TEST_F(SelectionGeometryTest, APointOfFInsideTheHandMakesItNegative) {
  double radius_m = 0;
  const Eigen::Vector3f inside = CapsuleMidpoint(&radius_m);
  ASSERT_GT(radius_m, 0.0);
  // One point of F deep inside a finger, one far away: the clearance is minus the depth of the
  // inner one (at least the capsule's radius; another shape may hold it deeper).
  const geometry::PointKdTree forbidden(
      std::vector<Eigen::Vector3f>{inside, Eigen::Vector3f(0.3f, 0.3f, 0.3f)});
  const float clearance_m = SignedForbiddenClearance(forbidden, pose_.data());
  EXPECT_LE(clearance_m, -static_cast<float>(radius_m) + 1e-6f);
  // The unsigned surface distance of the same point is positive: only the sign tells them apart.
  float unsigned_m = std::numeric_limits<float>::infinity();
  for (const Eigen::Vector3d& h : model_.SurfacePointsEigen(pose_.data())) {
    unsigned_m = std::min(unsigned_m, (h.cast<float>() - inside).norm());
  }
  EXPECT_GT(unsigned_m, 0.f);
  const geometry::PointKdTree alone(std::vector<Eigen::Vector3f>{inside});
  const steering::ParticleGeometry g = SelectionGeometry(alone, alone, pose_.data());
  EXPECT_FLOAT_EQ(g.clearance_m, clearance_m);
  EXPECT_GT(g.object_distance_m, 0.f);
}

TEST_F(SelectionGeometryTest, AnEmptyForbiddenRegionIsInfinitelyFar) {
  const geometry::PointKdTree empty(std::vector<Eigen::Vector3f>{});
  EXPECT_TRUE(std::isinf(SignedForbiddenClearance(empty, pose_.data())));
}

}  // namespace
}  // namespace negrasp::sampler
