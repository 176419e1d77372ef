#pragma once
// Reading and writing meshes and point clouds as OBJ and PLY, with part labels.
//
// PLY: ASCII and binary little-endian. Labels are the int vertex / face property "label"; part
// names are stored as header comments "comment part <label> <name>". Point normals are nx ny nz.
// Polygons are fan-triangulated on read. Unknown elements and properties are skipped.
// OBJ: vertices "v", faces "f" (v, v/vt, v/vt/vn, v//vn, negative indices, polygons fanned).
// Part labels are groups: the writer emits "g <part>" and "usemtl <part>" before each part's
// faces; the reader labels faces by their "g" group (by "usemtl" when the file has no groups),
// in order of first appearance. Point clouds in OBJ are "v" + "vn" with "p" point elements
// grouped the same way.
//
// Every reader validates strictly: truncated data, non-finite coordinates, out-of-range indices,
// malformed numbers and counts above ReadLimits give InvalidArgument with a message naming the
// file and the element; a missing file gives NotFound.
//
//   ASSIGN_OR_RETURN(TriangleMesh mesh, ReadMesh("mug.ply"));
//   RETURN_IF_ERROR(WriteMeshPly("out.ply", mesh, PlyFormat::kBinaryLittleEndian));

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/geometry/triangle_mesh.h"

namespace negrasp::geometry {

enum class PlyFormat { kAscii, kBinaryLittleEndian };

struct ReadLimits {
  int64_t max_vertices = 20'000'000;
  int64_t max_faces = 40'000'000;
};

// By extension (.obj / .ply, case-insensitive); InvalidArgument for others.
absl::StatusOr<TriangleMesh> ReadMesh(const std::string& path, const ReadLimits& limits = {});
absl::StatusOr<TriangleMesh> ReadMeshObj(const std::string& path, const ReadLimits& limits = {});
absl::StatusOr<TriangleMesh> ReadMeshPly(const std::string& path, const ReadLimits& limits = {});
// Parse from memory (the `name` appears in error messages).
absl::StatusOr<TriangleMesh> ParseMeshObj(const std::string& text, const std::string& name,
                                          const ReadLimits& limits = {});
absl::StatusOr<TriangleMesh> ParseMeshPly(const std::string& bytes, const std::string& name,
                                          const ReadLimits& limits = {});

absl::Status WriteMesh(const std::string& path, const TriangleMesh& mesh);  // by extension
absl::Status WriteMeshObj(const std::string& path, const TriangleMesh& mesh);
absl::Status WriteMeshPly(const std::string& path, const TriangleMesh& mesh,
                          PlyFormat format = PlyFormat::kBinaryLittleEndian);

// Point clouds. A PLY with faces reads as its vertices.
absl::StatusOr<PointCloud> ReadPointCloud(const std::string& path, const ReadLimits& limits = {});
absl::StatusOr<PointCloud> ParsePointCloudPly(const std::string& bytes, const std::string& name,
                                              const ReadLimits& limits = {});
absl::StatusOr<PointCloud> ParsePointCloudObj(const std::string& text, const std::string& name,
                                              const ReadLimits& limits = {});
absl::Status WritePointCloud(const std::string& path, const PointCloud& cloud);  // by extension
absl::Status WritePointCloudPly(const std::string& path, const PointCloud& cloud,
                                PlyFormat format = PlyFormat::kBinaryLittleEndian);
absl::Status WritePointCloudObj(const std::string& path, const PointCloud& cloud);

// A mesh with an RGB colour per vertex (ColoredPly is what scene exports write).
struct ColoredMesh {
  TriangleMesh mesh;
  std::vector<Eigen::Matrix<uint8_t, 3, 1>> colors;  // one per vertex
};
absl::Status WriteColoredMeshPly(const std::string& path, const ColoredMesh& mesh,
                                 PlyFormat format = PlyFormat::kBinaryLittleEndian);

}  // namespace negrasp::geometry
