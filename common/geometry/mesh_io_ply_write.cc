// The PLY writer (ASCII and binary little-endian) of mesh_io.h.
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/geometry/internal/mesh_io_common.h"
#include "common/geometry/mesh_io.h"
#include "common/status/status_macros.h"

namespace negrasp::geometry {
namespace {

using internal::AppendFloat;
using internal::SafeName;
using internal::WriteFileBytes;

// Binary / ASCII PLY writer over a fixed set of scalar and list properties.
class PlyWriter {
 public:
  explicit PlyWriter(PlyFormat format) : binary_(format == PlyFormat::kBinaryLittleEndian) {}

  std::string Header(const std::vector<std::string>& part_names,
                     const std::vector<std::string>& element_lines) const {
    std::string h = "ply\n";
    h += binary_ ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n";
    h += "comment negrasp geometry, metres\n";
    for (size_t l = 0; l < part_names.size(); ++l) {
      absl::StrAppend(&h, "comment part ", l, " ", SafeName(part_names[l], static_cast<int>(l)),
                      "\n");
    }
    for (const auto& line : element_lines) absl::StrAppend(&h, line, "\n");
    h += "end_header\n";
    return h;
  }
  void Float(std::string* out, float v) const {
    if (binary_) {
      out->append(reinterpret_cast<const char*>(&v), 4);
    } else {
      AppendFloat(out, v);
      out->push_back(' ');
    }
  }
  void Int(std::string* out, int32_t v) const {
    if (binary_) {
      out->append(reinterpret_cast<const char*>(&v), 4);
    } else {
      absl::StrAppend(out, v, " ");
    }
  }
  void UChar(std::string* out, uint8_t v) const {
    if (binary_) {
      out->push_back(static_cast<char>(v));
    } else {
      absl::StrAppend(out, static_cast<int>(v), " ");
    }
  }
  void EndItem(std::string* out) const {
    if (!binary_) {
      if (!out->empty() && out->back() == ' ') out->pop_back();
      out->push_back('\n');
    }
  }

 private:
  bool binary_;
};

std::string PlyMeshBytes(const TriangleMesh& mesh,
                         const std::vector<Eigen::Matrix<uint8_t, 3, 1>>* colors,
                         PlyFormat format) {
  PlyWriter w(format);
  std::vector<std::string> lines = {absl::StrCat("element vertex ", mesh.vertices.size()),
                                    "property float x", "property float y", "property float z"};
  if (colors) {
    lines.insert(lines.end(),
                 {"property uchar red", "property uchar green", "property uchar blue"});
  }
  lines.push_back(absl::StrCat("element face ", mesh.triangles.size()));
  lines.push_back("property list uchar int vertex_indices");
  if (mesh.has_labels()) lines.push_back("property int label");
  std::string out = w.Header(mesh.part_names, lines);
  out.reserve(out.size() + mesh.vertices.size() * 16 + mesh.triangles.size() * 17);
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) w.Float(&out, mesh.vertices[i][k]);
    if (colors) {
      for (int k = 0; k < 3; ++k) w.UChar(&out, (*colors)[i][k]);
    }
    w.EndItem(&out);
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    w.UChar(&out, 3);
    for (int k = 0; k < 3; ++k) w.Int(&out, mesh.triangles[t][k]);
    if (mesh.has_labels()) w.Int(&out, mesh.face_labels[t]);
    w.EndItem(&out);
  }
  return out;
}

}  // namespace

absl::Status WriteMeshPly(const std::string& path, const TriangleMesh& mesh, PlyFormat format) {
  RETURN_IF_ERROR(ValidateMesh(mesh));
  return WriteFileBytes(path, PlyMeshBytes(mesh, nullptr, format));
}

absl::Status WriteColoredMeshPly(const std::string& path, const ColoredMesh& mesh,
                                 PlyFormat format) {
  RETURN_IF_ERROR(ValidateMesh(mesh.mesh));
  if (mesh.colors.size() != mesh.mesh.vertices.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat(mesh.colors.size(), " colours for ", mesh.mesh.vertices.size(), " vertices"));
  }
  return WriteFileBytes(path, PlyMeshBytes(mesh.mesh, &mesh.colors, format));
}

absl::Status WritePointCloudPly(const std::string& path, const PointCloud& cloud,
                                PlyFormat format) {
  RETURN_IF_ERROR(ValidatePointCloud(cloud));
  PlyWriter w(format);
  std::vector<std::string> lines = {absl::StrCat("element vertex ", cloud.points.size()),
                                    "property float x", "property float y", "property float z"};
  if (cloud.has_normals()) {
    lines.insert(lines.end(), {"property float nx", "property float ny", "property float nz"});
  }
  if (cloud.has_labels()) lines.push_back("property int label");
  std::string out = w.Header(cloud.part_names, lines);
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    for (int k = 0; k < 3; ++k) w.Float(&out, cloud.points[i][k]);
    if (cloud.has_normals()) {
      for (int k = 0; k < 3; ++k) w.Float(&out, cloud.normals[i][k]);
    }
    if (cloud.has_labels()) w.Int(&out, cloud.labels[i]);
    w.EndItem(&out);
  }
  return WriteFileBytes(path, out);
}

}  // namespace negrasp::geometry
