#include "common/geometry/triangle_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/geometry/primitives.h"

namespace negrasp::geometry {
namespace {

TriangleMesh UnitTetrahedron() {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(TriangleMeshTest, ValidateRejectsBadInput) {
  TriangleMesh m = UnitTetrahedron();
  EXPECT_TRUE(ValidateMesh(m).ok());
  m.triangles[2][1] = 4;
  absl::Status s = ValidateMesh(m);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("triangle 2 index 4"), std::string::npos) << s;
  m = UnitTetrahedron();
  m.vertices[1].y() = std::nanf("");
  EXPECT_EQ(ValidateMesh(m).code(), absl::StatusCode::kInvalidArgument);
  m = UnitTetrahedron();
  m.face_labels = {0, 1};
  EXPECT_EQ(ValidateMesh(m).code(), absl::StatusCode::kInvalidArgument);
  m.face_labels = {0, 0, 1, 2};
  m.part_names = {"a", "b"};
  EXPECT_EQ(ValidateMesh(m).code(), absl::StatusCode::kInvalidArgument);
  m.part_names = {"a", "b", "c"};
  EXPECT_TRUE(ValidateMesh(m).ok());
  PointCloud c;
  c.points = {{0, 0, 0}, {1, 1, 1}};
  c.normals = {{0, 0, 1}};
  EXPECT_EQ(ValidatePointCloud(c).code(), absl::StatusCode::kInvalidArgument);
}

TEST(TriangleMeshTest, VolumeAreaBoxAndWatertight) {
  TriangleMesh m = UnitTetrahedron();
  EXPECT_NEAR(SignedVolume(m), 1.0 / 6.0, 1e-9);
  EXPECT_NEAR(SurfaceArea(m), 1.5 + std::sqrt(3.0) / 2.0, 1e-6);
  EXPECT_TRUE(IsWatertight(m));
  EXPECT_TRUE(AnalyzeEdges(m).consistently_oriented);
  FlipWinding(&m);
  EXPECT_NEAR(SignedVolume(m), -1.0 / 6.0, 1e-9);
  Aabb box = BoundingBox(m);
  EXPECT_EQ(box.min, Eigen::Vector3f(0, 0, 0));
  EXPECT_EQ(box.max, Eigen::Vector3f(1, 1, 1));
  m.triangles.pop_back();
  EdgeReport r = AnalyzeEdges(m);
  EXPECT_FALSE(r.watertight());
  EXPECT_EQ(r.boundary_edges, 3);
  // A fin: a fourth face on one edge makes it non-manifold.
  TriangleMesh t = UnitTetrahedron();
  t.vertices.push_back({1, 1, -1});
  t.triangles.push_back({0, 1, 4});
  r = AnalyzeEdges(t);
  EXPECT_EQ(r.nonmanifold_edges, 1);
  EXPECT_FALSE(IsWatertight(t));
}

TEST(TriangleMeshTest, TransformsKeepVolumeSign) {
  TriangleMesh m = UnitTetrahedron();
  Translate(&m, {1, 2, 3});
  EXPECT_NEAR(SignedVolume(m), 1.0 / 6.0, 1e-6);
  Scale(&m, 2.f);
  EXPECT_NEAR(SignedVolume(m), 8.0 / 6.0, 1e-5);
  Scale(&m, Eigen::Vector3f(-1, 1, 1));  // mirror flips winding back to outward
  EXPECT_NEAR(SignedVolume(m), 8.0 / 6.0, 1e-5);
  Eigen::Affine3f a = Eigen::Affine3f::Identity();
  a.linear() = Eigen::Vector3f(1, 1, -0.5f).asDiagonal();
  Transform(&m, a);
  EXPECT_NEAR(SignedVolume(m), 4.0 / 6.0, 1e-5);
}

TEST(TriangleMeshTest, MergeRemapsLabelsByName) {
  TriangleMesh a = MakeBox({0.1f, 0.1f, 0.1f});
  SetAllFaceLabels(&a, 0, "mug_body");
  TriangleMesh b = MakeBox({0.05f, 0.05f, 0.05f});
  SetAllFaceLabels(&b, 1, "mug_handle");
  TriangleMesh c = MakeBox({0.02f, 0.02f, 0.02f});
  SetAllFaceLabels(&c, 0, "mug_handle");            // same name, different local label
  TriangleMesh d = MakeBox({0.01f, 0.01f, 0.01f});  // unlabelled
  TriangleMesh merged = MergeMeshes({a, b, c, d});
  ASSERT_TRUE(ValidateMesh(merged).ok()) << ValidateMesh(merged);
  EXPECT_EQ(merged.vertices.size(), 32u);
  EXPECT_EQ(merged.triangles.size(), 48u);
  EXPECT_EQ(merged.part_names[0], "mug_body");
  EXPECT_EQ(merged.part_names[merged.face_labels[12]], "mug_handle");
  EXPECT_EQ(merged.face_labels[12], merged.face_labels[24]);
  EXPECT_EQ(merged.face_labels[36], -1);
  EXPECT_EQ(merged.triangles[12][0], a.triangles[0][0] + 8);
  EXPECT_TRUE(AnalyzeEdges(merged).watertight());
}

TEST(TriangleMeshTest, WeldJoinsSplitSeams) {
  TriangleMesh m = UnitTetrahedron();
  // Split every face onto its own vertices.
  TriangleMesh split;
  for (const auto& f : m.triangles) {
    const int base = static_cast<int>(split.vertices.size());
    for (int k = 0; k < 3; ++k)
      split.vertices.push_back(m.vertices[f[k]] + Eigen::Vector3f::Constant(1e-8f));
    split.triangles.emplace_back(base, base + 1, base + 2);
  }
  EXPECT_FALSE(IsWatertight(split));
  WeldVertices(&split, 1e-6f);
  EXPECT_EQ(split.vertices.size(), 4u);
  EXPECT_TRUE(IsWatertight(split));
}

TEST(TriangleMeshTest, SamplingIsProportionalToAreaAndCarriesLabels) {
  // Two boxes: areas 24 * 0.1^2 = 0.24 and 24 * 0.05^2 = 0.06 (4:1).
  TriangleMesh big = MakeBox({0.1f, 0.1f, 0.1f});
  SetAllFaceLabels(&big, 0, "big");
  TriangleMesh small =
      MakeBox({0.05f, 0.05f, 0.05f}, Eigen::Affine3f(Eigen::Translation3f(1.f, 0.f, 0.f)));
  SetAllFaceLabels(&small, 1, "small");
  TriangleMesh both = MergeMeshes({big, small});
  const int n = 20000;
  PointCloud c = SampleSurface(both, n, 42);
  ASSERT_EQ(c.size(), static_cast<size_t>(n));
  ASSERT_TRUE(ValidatePointCloud(c).ok());
  int small_count = 0;
  for (int i = 0; i < n; ++i) {
    const bool on_small = c.points[i].x() > 0.5f;
    EXPECT_EQ(c.labels[i], on_small ? 1 : 0);
    small_count += on_small;
    // Points lie on the surface: max |coordinate| equals the half extent.
    const Eigen::Vector3f local = on_small ? c.points[i] - Eigen::Vector3f(1, 0, 0) : c.points[i];
    EXPECT_NEAR(local.cwiseAbs().maxCoeff(), on_small ? 0.05f : 0.1f, 1e-5f);
    EXPECT_NEAR(c.normals[i].norm(), 1.f, 1e-5f);
    // Box normals point outward: along the dominant axis of the local point.
    EXPECT_GT(c.normals[i].dot(local), 0.f);
  }
  // Expected fraction 0.2; binomial sd = sqrt(0.16 / 20000) = 0.0028.
  EXPECT_NEAR(small_count / static_cast<double>(n), 0.2, 0.012);
  // Within the big box, each of the 6 faces gets ~1/6.
  int top = 0;
  for (int i = 0; i < n; ++i) top += c.points[i].z() > 0.0999f && c.points[i].x() < 0.5f;
  EXPECT_NEAR(top / (0.8 * n), 1.0 / 6.0, 0.02);
  // Deterministic for a seed, different across seeds.
  PointCloud c2 = SampleSurface(both, n, 42);
  PointCloud c3 = SampleSurface(both, n, 43);
  EXPECT_EQ(c.points[123], c2.points[123]);
  EXPECT_NE(c.points[123], c3.points[123]);
}

}  // namespace
}  // namespace negrasp::geometry
