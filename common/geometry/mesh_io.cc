// The readers and writers of mesh_io.h by file extension; the formats are mesh_io_ply_read.cc,
// mesh_io_ply_write.cc and mesh_io_obj.cc.
#include "common/geometry/mesh_io.h"

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "common/geometry/internal/mesh_io_common.h"
#include "common/status/status_macros.h"

namespace negrasp::geometry {
namespace {

using internal::ReadFileBytes;

std::string Extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  return absl::AsciiStrToLower(path.substr(dot + 1));
}

}  // namespace

absl::StatusOr<TriangleMesh> ReadMesh(const std::string& path, const ReadLimits& limits) {
  const std::string ext = Extension(path);
  if (ext == "ply") return ReadMeshPly(path, limits);
  if (ext == "obj") return ReadMeshObj(path, limits);
  return absl::InvalidArgumentError(absl::StrCat(path, ": unknown mesh extension '", ext, "'"));
}

absl::Status WriteMesh(const std::string& path, const TriangleMesh& mesh) {
  const std::string ext = Extension(path);
  if (ext == "ply") return WriteMeshPly(path, mesh);
  if (ext == "obj") return WriteMeshObj(path, mesh);
  return absl::InvalidArgumentError(absl::StrCat(path, ": unknown mesh extension '", ext, "'"));
}

absl::StatusOr<PointCloud> ReadPointCloud(const std::string& path, const ReadLimits& limits) {
  const std::string ext = Extension(path);
  if (ext != "ply" && ext != "obj") {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": unknown point cloud extension '", ext, "'"));
  }
  ASSIGN_OR_RETURN(std::string bytes, ReadFileBytes(path));
  if (ext == "ply") return ParsePointCloudPly(bytes, path, limits);
  return ParsePointCloudObj(bytes, path, limits);
}

absl::Status WritePointCloud(const std::string& path, const PointCloud& cloud) {
  const std::string ext = Extension(path);
  if (ext == "ply") return WritePointCloudPly(path, cloud);
  if (ext == "obj") return WritePointCloudObj(path, cloud);
  return absl::InvalidArgumentError(
      absl::StrCat(path, ": unknown point cloud extension '", ext, "'"));
}

}  // namespace negrasp::geometry
