#include "common/geometry/mesh_io.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "common/geometry/primitives.h"

namespace negrasp::geometry {
namespace {

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TEST_TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/negrasp_geometry_" + std::to_string(::getpid()) + "_" +
         name;
}

TriangleMesh LabelledMug() {
  TriangleMesh body = MakeCylinder(0.04f, 0.1f, 24);
  SetAllFaceLabels(&body, 0, "mug_body");
  TriangleMesh handle = MakeTorusSegment(
      0.03f, 0.006f, -1.5f, 1.5f, 12, 8,
      Eigen::Translation3f(0.04f, 0, 0) * Eigen::AngleAxisf(1.5707963f, Eigen::Vector3f::UnitX()));
  SetAllFaceLabels(&handle, 1, "mug_handle");
  return MergeMeshes({body, handle});
}

void ExpectSameMesh(const TriangleMesh& a, const TriangleMesh& b, float tol) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_LE((a.vertices[i] - b.vertices[i]).cwiseAbs().maxCoeff(), tol) << i;
  }
  for (size_t t = 0; t < a.triangles.size(); ++t) EXPECT_EQ(a.triangles[t], b.triangles[t]) << t;
  EXPECT_EQ(a.face_labels, b.face_labels);
  EXPECT_EQ(a.part_names, b.part_names);
}

TEST(MeshIoTest, MeshRoundTripsInEveryFormat) {
  const TriangleMesh mug = LabelledMug();
  ASSERT_TRUE(ValidateMesh(mug).ok());
  for (const char* name : {"mug.obj", "mug_ascii.ply", "mug_bin.ply"}) {
    SCOPED_TRACE(name);
    const std::string path = TempPath(name);
    const std::string n(name);
    absl::Status w = n == "mug.obj" ? WriteMeshObj(path, mug)
                     : n == "mug_ascii.ply"
                         ? WriteMeshPly(path, mug, PlyFormat::kAscii)
                         : WriteMeshPly(path, mug, PlyFormat::kBinaryLittleEndian);
    ASSERT_TRUE(w.ok()) << w;
    absl::StatusOr<TriangleMesh> back = ReadMesh(path);
    ASSERT_TRUE(back.ok()) << back.status();
    // Binary stores float32 exactly; text uses 9 significant digits (exact for float).
    ExpectSameMesh(mug, *back, 0.f);
    EXPECT_TRUE(IsWatertight(*back));
    std::remove(path.c_str());
  }
}

TEST(MeshIoTest, PointCloudRoundTripsWithNormalsAndLabels) {
  PointCloud cloud = SampleSurface(LabelledMug(), 500, 3);
  for (const char* name : {"c.obj", "c_bin.ply", "c_ascii.ply"}) {
    SCOPED_TRACE(name);
    const std::string path = TempPath(name);
    absl::Status w = std::string(name) == "c_ascii.ply"
                         ? WritePointCloudPly(path, cloud, PlyFormat::kAscii)
                         : WritePointCloud(path, cloud);
    ASSERT_TRUE(w.ok()) << w;
    absl::StatusOr<PointCloud> back = ReadPointCloud(path);
    ASSERT_TRUE(back.ok()) << back.status();
    ASSERT_EQ(back->size(), cloud.size());
    EXPECT_EQ(back->points, cloud.points);
    EXPECT_EQ(back->normals, cloud.normals);
    EXPECT_EQ(back->labels, cloud.labels);
    EXPECT_EQ(back->part_names, cloud.part_names);
    std::remove(path.c_str());
  }
}

TEST(MeshIoTest, ObjReaderHandlesGroupsPolygonsAndNegativeIndices) {
  const std::string obj =
      "# a quad and a triangle\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "usemtl red\n"
      "g lid\n"
      "f 1/1/1 2/1/1 3/1/1 4/1/1\n"
      "g body extra\n"
      "f -4//1 -2//1 -1//1\n"
      "g lid\n"
      "f 1 3 4\n";
  absl::StatusOr<TriangleMesh> m = ParseMeshObj(obj, "mem.obj");
  ASSERT_TRUE(m.ok()) << m.status();
  ASSERT_EQ(m->triangles.size(), 4u);
  EXPECT_EQ(m->triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(m->triangles[1], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(m->triangles[2], Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(m->face_labels, (std::vector<int>{0, 0, 1, 0}));
  EXPECT_EQ(m->part_names, (std::vector<std::string>{"lid", "body"}));
  // Without groups, usemtl names the parts.
  absl::StatusOr<TriangleMesh> mtl =
      ParseMeshObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 1 3 2\n", "m");
  ASSERT_TRUE(mtl.ok());
  EXPECT_EQ(mtl->face_labels, (std::vector<int>{0, 1}));
  EXPECT_EQ(mtl->part_names, (std::vector<std::string>{"a", "b"}));
  // No groups at all: no labels.
  absl::StatusOr<TriangleMesh> plain = ParseMeshObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "p");
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(plain->has_labels());
}

void ExpectInvalid(const absl::StatusOr<TriangleMesh>& m, const std::string& needle) {
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument) << m.status();
  EXPECT_NE(m.status().message().find(needle), std::string::npos) << m.status();
}

TEST(MeshIoTest, ObjReaderRejectsBadInput) {
  ExpectInvalid(ParseMeshObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "bad.obj"),
                "line 4: index 4 outside [1, 3]");
  ExpectInvalid(ParseMeshObj("v 0 0 0\nv 1 nan 0\n", "bad.obj"), "line 2: vertex is not finite");
  ExpectInvalid(ParseMeshObj("v 0 0 0\nv 1 inf 0\n", "bad.obj"), "not finite");
  ExpectInvalid(ParseMeshObj("v 0 0\n", "bad.obj"), "needs 3 numbers");
  ExpectInvalid(ParseMeshObj("v 0 0 x\n", "bad.obj"), "malformed number 'x'");
  ExpectInvalid(ParseMeshObj("v 0 0 0\nf 1 -5 1\n", "bad.obj"), "out of range");
  ExpectInvalid(ParseMeshObj("v 0 0 0\nv 0 0 0\nf 1 2\n", "bad.obj"), "face with < 3");
  ReadLimits limits;
  limits.max_vertices = 2;
  ExpectInvalid(ParseMeshObj("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "big.obj", limits), "limit of 2");
  absl::StatusOr<TriangleMesh> missing = ReadMesh("/nonexistent/x.obj");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(ReadMesh("x.stl").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(MeshIoTest, PlyReaderRejectsBadInput) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  ASSERT_TRUE(ParseMeshPly(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "ok.ply").ok());
  ExpectInvalid(ParseMeshPly(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "b.ply"),
                "face 0 index 3 outside [0, 3)");
  ExpectInvalid(ParseMeshPly(header + "0 0 0\n1 0 0\n0 1 nan\n3 0 1 2\n", "b.ply"),
                "vertex 2 is not finite");
  ExpectInvalid(ParseMeshPly(header + "0 0 0\n1 0 0\n0 1", "b.ply"), "truncated ASCII data");
  ExpectInvalid(ParseMeshPly("ply\nformat ascii 1.0\nelement vertex 3\n", "b.ply"),
                "truncated header");
  ExpectInvalid(ParseMeshPly("solid x\n", "b.ply"), "not a PLY file");
  ExpectInvalid(ParseMeshPly("ply\nformat binary_big_endian 1.0\nend_header\n", "b.ply"),
                "unsupported PLY format");
  ReadLimits limits;
  limits.max_faces = 0;
  ExpectInvalid(ParseMeshPly(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "b.ply", limits),
                "1 faces exceed the limit of 0");
  // Truncated binary: drop the last bytes of a valid file.
  const std::string path = TempPath("trunc.ply");
  ASSERT_TRUE(WriteMeshPly(path, MakeBox({1, 1, 1}), PlyFormat::kBinaryLittleEndian).ok());
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  ASSERT_TRUE(ParseMeshPly(bytes, "full.ply").ok());
  ExpectInvalid(ParseMeshPly(bytes.substr(0, bytes.size() - 5), "t.ply"), "truncated binary data");
  // A huge declared count with no data fails fast on truncation, not on allocation.
  ExpectInvalid(ParseMeshPly("ply\nformat binary_little_endian 1.0\nelement vertex 19000000\n"
                             "property float x\nproperty float y\nproperty float z\nend_header\n",
                             "huge.ply"),
                "truncated binary data");
}

TEST(MeshIoTest, PlyReadsForeignLayouts) {
  // Double coordinates, extra properties, a quad, uint indices, an unknown element.
  const std::string ply =
      "ply\nformat ascii 1.0\ncomment made elsewhere\nelement vertex 4\nproperty double x\n"
      "property double y\nproperty double z\nproperty uchar red\nelement face 1\n"
      "property list uint uint vertex_index\nproperty int label\nelement edge 1\n"
      "property int vertex1\nproperty int vertex2\nend_header\n"
      "0 0 0 255\n1 0 0 0\n1 1 0 0\n0 1 0 9\n4 0 1 2 3 2\n0 1\n";
  absl::StatusOr<TriangleMesh> m = ParseMeshPly(ply, "foreign.ply");
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->triangles.size(), 2u);
  EXPECT_EQ(m->face_labels, (std::vector<int>{2, 2}));
}

TEST(MeshIoTest, ColoredPlyWrites) {
  ColoredMesh cm;
  cm.mesh = MakeBox({1, 1, 1});
  cm.colors.assign(cm.mesh.vertices.size(), {200, 10, 10});
  const std::string path = TempPath("col.ply");
  ASSERT_TRUE(WriteColoredMeshPly(path, cm, PlyFormat::kAscii).ok());
  absl::StatusOr<TriangleMesh> back = ReadMesh(path);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->triangles.size(), 12u);
  cm.colors.pop_back();
  EXPECT_EQ(WriteColoredMeshPly(path, cm).code(), absl::StatusCode::kInvalidArgument);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace negrasp::geometry
