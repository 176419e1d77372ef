#include "common/geometry/primitives.h"

#include <gtest/gtest.h>

#include <cmath>

namespace negrasp::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

void ExpectClosedSolid(const TriangleMesh& m, double expected_volume, double rel_tol,
                       const char* what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(ValidateMesh(m).ok()) << ValidateMesh(m);
  const EdgeReport r = AnalyzeEdges(m);
  EXPECT_TRUE(r.watertight()) << "boundary " << r.boundary_edges << " nonmanifold "
                              << r.nonmanifold_edges;
  EXPECT_TRUE(r.consistently_oriented);
  EXPECT_TRUE(IsWatertight(m));
  const double v = SignedVolume(m);
  EXPECT_GT(v, 0.0);
  EXPECT_NEAR(v, expected_volume, rel_tol * expected_volume);
}

TEST(PrimitivesTest, AllPrimitivesAreClosedWithTheRightVolume) {
  // Polygonal approximations lose volume ~ (2 pi / segments)^2 / 6 relative: 64 segments -> 0.2%.
  ExpectClosedSolid(MakeBox({0.1f, 0.2f, 0.3f}), 8 * 0.006, 1e-5, "box");
  ExpectClosedSolid(MakeCylinder(0.04f, 0.1f, 64), kPi * 0.04 * 0.04 * 0.1, 0.005, "cylinder");
  ExpectClosedSolid(MakeFrustum(0.04f, 0.02f, 0.1f, 64),
                    kPi * 0.1 / 3 * (0.04 * 0.04 + 0.04 * 0.02 + 0.02 * 0.02), 0.005, "frustum");
  ExpectClosedSolid(MakeFrustum(0.04f, 0.f, 0.1f, 64), kPi * 0.04 * 0.04 * 0.1 / 3, 0.005, "cone");
  ExpectClosedSolid(MakeFrustum(0.f, 0.03f, 0.1f, 64), kPi * 0.03 * 0.03 * 0.1 / 3, 0.005,
                    "inverted cone");
  ExpectClosedSolid(MakeSphere(0.05f, 32, 64), 4.0 / 3 * kPi * 1.25e-4, 0.01, "sphere");
  ExpectClosedSolid(MakeEllipsoid({0.05f, 0.03f, 0.02f}, 32, 64), 4.0 / 3 * kPi * 3e-5, 0.01,
                    "ellipsoid");
  ExpectClosedSolid(MakeCapsule(0.01f, 0.045f, 16, 64), kPi * 1e-4 * 0.045 + 4.0 / 3 * kPi * 1e-6,
                    0.01, "capsule");
  ExpectClosedSolid(MakeCapsule(0.01f, 0.f, 16, 64), 4.0 / 3 * kPi * 1e-6, 0.01, "zero capsule");
  ExpectClosedSolid(MakeTorus(0.03f, 0.006f, 64, 32), 2 * kPi * kPi * 0.03 * 0.006 * 0.006, 0.01,
                    "torus");
  ExpectClosedSolid(MakeTorusSegment(0.03f, 0.006f, -kPi / 2, kPi / 2, 64, 32),
                    kPi * kPi * 0.03 * 0.006 * 0.006, 0.01, "torus segment");
  ExpectClosedSolid(MakeTube({{0, 0, 0}, {0, 0, 0.1f}, {0.05f, 0, 0.15f}}, 0.005f, 32),
                    kPi * 2.5e-5 * (0.1 + std::sqrt(0.005)), 0.05, "tube");
  ExpectClosedSolid(
      MakeRevolution({{0.f, 0.f}, {0.03f, 0.f}, {0.03f, 0.1f}, {0.01f, 0.12f}, {0.01f, 0.14f}}, 64),
      kPi * (0.03 * 0.03 * 0.1 + 0.02 / 3 * (0.03 * 0.03 + 0.03 * 0.01 + 0.01 * 0.01) +
             0.01 * 0.01 * 0.02),
      0.005, "bottle lathe");
}

TEST(PrimitivesTest, ExtrudedNonConvexPolygon) {
  // An L shape (area 3 unit squares of 1 cm), given clockwise on purpose.
  std::vector<Eigen::Vector2f> l = {{0, 0},         {0, 0.02f},     {0.01f, 0.02f},
                                    {0.01f, 0.01f}, {0.02f, 0.01f}, {0.02f, 0}};
  TriangleMesh m = MakeExtrudedPolygon(l, 0.004f);
  ExpectClosedSolid(m, 3e-4 * 0.004, 1e-4, "L prism");
  EXPECT_EQ(m.triangles.size(), 2u * 4 + 2u * 6);
}

TEST(PrimitivesTest, TransformIsApplied) {
  Eigen::Affine3f t = Eigen::Translation3f(0.1f, 0.2f, 0.3f) *
                      Eigen::AngleAxisf(static_cast<float>(kPi / 2), Eigen::Vector3f::UnitX());
  TriangleMesh m = MakeCylinder(0.01f, 0.1f, 16, t);
  const Aabb box = BoundingBox(m);
  // The z axis maps to -y: the cylinder spans y in [0.15, 0.25].
  EXPECT_NEAR(box.min.y(), 0.15f, 1e-5f);
  EXPECT_NEAR(box.max.y(), 0.25f, 1e-5f);
  EXPECT_NEAR(box.center().x(), 0.1f, 1e-5f);
  EXPECT_NEAR(box.center().z(), 0.3f, 1e-5f);
  EXPECT_GT(SignedVolume(m), 0.0);
  // A mirroring transform keeps the mesh outward.
  Eigen::Affine3f mirror(Eigen::Scaling(Eigen::Vector3f(-1.f, 1.f, 1.f)));
  EXPECT_GT(SignedVolume(MakeTorus(0.03f, 0.01f, 16, 8, mirror)), 0.0);
}

TEST(PrimitivesTest, CapsuleSpansSegmentPlusRadius) {
  TriangleMesh m = MakeCapsule(0.01f, 0.04f, 8, 16);
  const Aabb box = BoundingBox(m);
  EXPECT_NEAR(box.min.z(), -0.03f, 1e-6f);
  EXPECT_NEAR(box.max.z(), 0.03f, 1e-6f);
  for (const auto& v : m.vertices) {
    const float zc = std::clamp(v.z(), -0.02f, 0.02f);
    EXPECT_NEAR((v - Eigen::Vector3f(0, 0, zc)).norm(), 0.01f, 1e-6f);
  }
}

}  // namespace
}  // namespace negrasp::geometry
