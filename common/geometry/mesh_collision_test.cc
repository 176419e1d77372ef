#include "common/geometry/mesh_collision.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/geometry/primitives.h"

namespace negrasp::geometry {
namespace {

class MeshColliderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A 10 cm cube centred at the origin.
    auto c = MeshCollider::Create(MakeBox({0.05f, 0.05f, 0.05f}));
    ASSERT_TRUE(c.ok()) << c.status();
    cube_ = std::move(*c);
  }
  static Capsule AlongY(double x, double radius) {
    return {{x, -0.02, 0.0}, {x, 0.02, 0.0}, radius};
  }
  std::unique_ptr<MeshCollider> cube_;
};

TEST_F(MeshColliderTest, CapsuleDistances) {
  EXPECT_TRUE(cube_->watertight());
  Eigen::Vector3d on_mesh, on_shape;
  EXPECT_NEAR(cube_->Distance(AlongY(0.1, 0.01), &on_mesh, &on_shape), 0.04, 1e-6);
  EXPECT_NEAR(on_mesh.x(), 0.05, 1e-6);
  EXPECT_NEAR(on_shape.x(), 0.09, 1e-6);
  EXPECT_NEAR(cube_->SignedDistance(AlongY(0.1, 0.01)), 0.04, 1e-6);
  EXPECT_EQ(cube_->PenetrationDepth(AlongY(0.1, 0.01)), 0.0);
  // Capsule along a diagonal direction, far corner: distance from (0.1, 0.1, 0) to the edge.
  Capsule diag{{0.1, 0.1, -0.01}, {0.1, 0.1, 0.01}, 0.005};
  EXPECT_NEAR(cube_->Distance(diag), std::sqrt(2.0) * 0.05 - 0.005, 1e-6);
}

TEST_F(MeshColliderTest, CapsulePenetration) {
  // Capsule surface reaches x = 0.045: 5 mm into the face at x = 0.05.
  const double depth = cube_->PenetrationDepth(AlongY(0.055, 0.01));
  EXPECT_NEAR(depth, 0.005, 5e-4);
  EXPECT_NEAR(cube_->SignedDistance(AlongY(0.055, 0.01)), -depth, 1e-12);
  EXPECT_EQ(cube_->Distance(AlongY(0.055, 0.01)), 0.0);
  // Wholly inside: no triangle is touched, the inside test reports it as deep.
  EXPECT_TRUE(cube_->Contains({0, 0, 0}));
  EXPECT_FALSE(cube_->Contains({0.06, 0, 0}));
  const double inside = cube_->PenetrationDepth(AlongY(0.0, 0.01));
  // Nearest faces are y = +-0.05: 0.05 - 0.02 - 0.01 = 0.02 away, plus the 0.02 thickness.
  EXPECT_NEAR(inside, 0.02 + 0.02, 1e-4);
  // Axis crossing the face: radius + depth of the inner end point below the surface.
  const Capsule crossing{{0.03, 0, 0}, {0.07, 0, 0}, 0.01};
  EXPECT_NEAR(cube_->PenetrationDepth(crossing), 0.01 + 0.02, 1e-4);
  // Depth grows monotonically as the capsule is pushed in.
  double previous = 0.0;
  for (double x = 0.065; x > 0.0; x -= 0.005) {
    const double d = cube_->PenetrationDepth(AlongY(x, 0.01));
    EXPECT_GE(d, previous - 1e-4) << x;
    previous = d;
  }
  EXPECT_LT(cube_->SignedDistance(AlongY(0.0, 0.01)), -0.035);
}

TEST_F(MeshColliderTest, BoxQueries) {
  OrientedBox box;
  box.pose.translation() = Eigen::Vector3d(0.2, 0, 0);
  box.half_extents_m = Eigen::Vector3d::Constant(0.02);
  EXPECT_NEAR(cube_->Distance(box), 0.13, 1e-6);
  box.pose.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(cube_->Distance(box), 0.15 - 0.02 * std::sqrt(2.0), 1e-6);
  box.pose = Eigen::Isometry3d::Identity();
  box.pose.translation() = Eigen::Vector3d(0.065, 0, 0);  // 5 mm overlap
  EXPECT_NEAR(cube_->PenetrationDepth(box), 0.005, 5e-4);
  EXPECT_LT(cube_->SignedDistance(box), 0.0);
}

TEST(MeshColliderStandalone, RejectsInvalidMeshAndOpenMeshHasNoInside) {
  TriangleMesh bad = MakeBox({1, 1, 1});
  bad.triangles[0][0] = 99;
  EXPECT_EQ(MeshCollider::Create(bad).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MeshCollider::Create(TriangleMesh()).status().code(),
            absl::StatusCode::kInvalidArgument);
  TriangleMesh open = MakeBox({0.05f, 0.05f, 0.05f});
  open.triangles.pop_back();
  auto c = MeshCollider::Create(open);
  ASSERT_TRUE(c.ok());
  EXPECT_FALSE((*c)->watertight());
  EXPECT_FALSE((*c)->Contains({0, 0, 0}));
}

TEST(MeshColliderStandalone, SphereMeshDistanceMatchesAnalytic) {
  auto c = MeshCollider::Create(MakeSphere(0.05f, 48, 96));
  ASSERT_TRUE(c.ok());
  Capsule cap{{0, 0, 0.1}, {0, 0, 0.12}, 0.01};
  // Analytic: 0.1 - 0.05 - 0.01 = 0.04; the pole vertex is exact.
  EXPECT_NEAR((*c)->Distance(cap), 0.04, 1e-5);
  Capsule side{{0.08, 0, -0.01}, {0.08, 0, 0.01}, 0.01};
  EXPECT_NEAR((*c)->Distance(side), 0.02, 2e-4);  // facets sit slightly inside the sphere
}

TEST(MeshColliderStandalone, ContainsAgreesWithBruteForceAndGeometry) {
  auto c = MeshCollider::Create(MakeTorus(0.05f, 0.02f, 48, 24));
  ASSERT_TRUE(c.ok());
  uint64_t state = 12345;
  auto uniform = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  int inside = 0, checked = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d p(0.16 * uniform() - 0.08, 0.16 * uniform() - 0.08,
                            0.06 * uniform() - 0.03);
    // Distance from the tube's centre circle; skip points within 1 mm of the surface, where
    // the tessellation and the analytic torus disagree.
    const double ring = std::hypot(std::hypot(p.x(), p.y()) - 0.05, p.z());
    if (std::abs(ring - 0.02) < 1e-3) continue;
    ++checked;
    const bool expected = ring < 0.02;
    inside += expected;
    EXPECT_EQ((*c)->Contains(p), expected) << p.transpose();
    EXPECT_EQ((*c)->ContainsBruteForce(p), expected) << p.transpose();
  }
  EXPECT_GT(inside, 20);
  EXPECT_GT(checked, 300);
}

}  // namespace
}  // namespace negrasp::geometry
