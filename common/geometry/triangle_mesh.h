#pragma once
// TriangleMesh and PointCloud: the project's in-memory geometry, in metres, object frame.
//
// A TriangleMesh is an indexed triangle list with an optional part label per face (index into
// part_names, or -1 for "no part"); a PointCloud is points with optional normals and an optional
// part label per point. Both are plain structs: build them directly, validate with
// ValidateMesh / ValidatePointCloud before trusting external input (the readers in mesh_io.h do).
//
//   TriangleMesh mug = MakeCylinder(0.04, 0.10, 32);       // primitives.h
//   SetAllFaceLabels(&mug, 0, "mug_body");
//   PointCloud cloud = SampleSurface(mug, 2048, /*seed=*/7); // labels carried from faces
//
// What it is not: a half-edge structure; topology queries (EdgeReport) are computed on demand.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/types/span.h"

namespace negrasp::geometry {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;   // metres
  std::vector<Eigen::Vector3i> triangles;  // vertex indices, counter-clockwise seen from outside
  std::vector<int> face_labels;            // empty, or one per triangle (-1 = no part)
  std::vector<std::string> part_names;     // label -> name (may be empty even with labels)

  bool has_labels() const { return !face_labels.empty(); }
  size_t num_vertices() const { return vertices.size(); }
  size_t num_triangles() const { return triangles.size(); }
};

struct PointCloud {
  std::vector<Eigen::Vector3f> points;   // metres
  std::vector<Eigen::Vector3f> normals;  // empty, or unit normal per point
  std::vector<int> labels;               // empty, or one per point (-1 = no part)
  std::vector<std::string> part_names;   // label -> name

  bool has_normals() const { return !normals.empty(); }
  bool has_labels() const { return !labels.empty(); }
  size_t size() const { return points.size(); }
};

struct Aabb {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(0.f);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(0.f);
  Eigen::Vector3f center() const { return 0.5f * (min + max); }
  Eigen::Vector3f extent() const { return max - min; }
};

// ---- Validation: InvalidArgument with a message naming the offending element. ----
// Finite coordinates, indices in range, labels sized to the faces and each label in
// [-1, part_names.size()) when part_names is non-empty.
absl::Status ValidateMesh(const TriangleMesh& mesh);
absl::Status ValidatePointCloud(const PointCloud& cloud);

// ---- Measures ----
// Bounding box of the vertices (of the points); a zero box for an empty input.
Aabb BoundingBox(const TriangleMesh& mesh);
Aabb BoundingBox(const PointCloud& cloud);
double SurfaceArea(const TriangleMesh& mesh);  // m^2
double TriangleArea(const TriangleMesh& mesh, int triangle);
// Unit normal of a triangle (zero for a degenerate one), from its winding.
Eigen::Vector3f FaceNormal(const TriangleMesh& mesh, int triangle);
// Signed volume (m^3) by the divergence theorem; positive for a closed mesh wound outwards.
double SignedVolume(const TriangleMesh& mesh);

// Edge topology. A mesh is watertight when every undirected edge is shared by exactly two
// faces; consistently oriented when each directed edge occurs at most once.
struct EdgeReport {
  int64_t num_edges = 0;
  int64_t boundary_edges = 0;     // used by one face
  int64_t nonmanifold_edges = 0;  // used by three or more faces
  bool consistently_oriented = true;
  bool watertight() const { return boundary_edges == 0 && nonmanifold_edges == 0; }
};
EdgeReport AnalyzeEdges(const TriangleMesh& mesh);
bool IsWatertight(const TriangleMesh& mesh);

// ---- Editing ----
void Translate(TriangleMesh* mesh, const Eigen::Vector3f& offset_m);
void Scale(TriangleMesh* mesh, float factor);
void Scale(TriangleMesh* mesh, const Eigen::Vector3f& factors);  // flips winding if det < 0
// Applies an affine map to the vertices; flips the winding when it mirrors (det < 0).
void Transform(TriangleMesh* mesh, const Eigen::Affine3f& transform);
void Translate(PointCloud* cloud, const Eigen::Vector3f& offset_m);
void Scale(PointCloud* cloud, float factor);
// Reverses every triangle's winding.
void FlipWinding(TriangleMesh* mesh);
// Gives every face label `label` and makes part_names hold `name` at that index.
void SetAllFaceLabels(TriangleMesh* mesh, int label, const std::string& name);
// Concatenates meshes. Part names are merged by name (the same name gets the same label, in
// order of first appearance); if any input has labels the result has labels, and faces of
// unlabelled inputs get -1. Unnamed labels keep their numeric value.
TriangleMesh MergeMeshes(absl::Span<const TriangleMesh> meshes);
// Merges vertices closer than `tolerance_m` (grid hashing) and drops triangles that become
// degenerate. Used to make read meshes with split seams watertight.
void WeldVertices(TriangleMesh* mesh, float tolerance_m = 1e-6f);

// ---- Sampling ----
// `count` points distributed uniformly by area over the surface, with the face normal and the
// face label of the triangle they land on. Deterministic for a given seed.
// REQUIRES: the mesh has positive area (otherwise returns an empty cloud).
PointCloud SampleSurface(const TriangleMesh& mesh, int count, uint64_t seed);

}  // namespace negrasp::geometry
