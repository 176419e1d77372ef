// OBJ of mesh_io.h.
#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "common/geometry/internal/mesh_io_common.h"
#include "common/geometry/mesh_io.h"
#include "common/status/status_macros.h"

namespace negrasp::geometry {
namespace {

using internal::AppendFloat;
using internal::Invalid;
using internal::ParsePartComment;
using internal::ReadFileBytes;
using internal::SafeName;
using internal::WriteFileBytes;

struct ObjData {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> points;  // "p" elements (vertex indices)
  // Per triangle / per point: group, material and object ids (-1 = none).
  std::vector<std::array<int, 3>> face_groups, point_groups;
  std::vector<std::string> names[3];  // g, usemtl, o names by id
  std::map<int, std::string> part_comments;
};

absl::StatusOr<ObjData> ParseObj(absl::string_view text, const std::string& name,
                                 const ReadLimits& limits) {
  ObjData d;
  std::map<std::string, int> ids[3];
  std::array<int, 3> current = {-1, -1, -1};
  std::vector<std::pair<int64_t, int64_t>> pending;  // (line, index) of forward references
  int64_t line_no = 0;
  std::vector<int> poly;
  for (absl::string_view raw : absl::StrSplit(text, '\n')) {
    ++line_no;
    absl::string_view line = absl::StripAsciiWhitespace(raw);
    if (line.empty()) continue;
    if (line[0] == '#') {
      int label;
      std::string part;
      if (ParsePartComment(line.substr(1), &label, &part)) d.part_comments[label] = part;
      continue;
    }
    const size_t sp = line.find_first_of(" \t");
    const absl::string_view key = line.substr(0, sp);
    const absl::string_view rest = sp == absl::string_view::npos
                                       ? absl::string_view()
                                       : absl::StripAsciiWhitespace(line.substr(sp));
    auto where = [&]() { return absl::StrCat("line ", line_no); };
    if (key == "v" || key == "vn") {
      std::vector<absl::string_view> tok =
          absl::StrSplit(rest, absl::ByAnyChar(" \t"), absl::SkipEmpty());
      if (tok.size() < 3)
        return Invalid(name, absl::StrCat(where(), ": '", key, "' needs 3 numbers"));
      Eigen::Vector3f v;
      for (int k = 0; k < 3; ++k) {
        double x;
        if (!absl::SimpleAtod(tok[k], &x)) {
          return Invalid(name, absl::StrCat(where(), ": malformed number '", tok[k], "'"));
        }
        v[k] = static_cast<float>(x);
      }
      if (!v.allFinite()) {
        return Invalid(
            name, absl::StrCat(where(), ": ", key == "v" ? "vertex" : "normal", " is not finite"));
      }
      if (key == "v") {
        if (static_cast<int64_t>(d.vertices.size()) >= limits.max_vertices) {
          return Invalid(name, absl::StrCat("vertices exceed the limit of ", limits.max_vertices));
        }
        d.vertices.push_back(v);
      } else {
        d.normals.push_back(v);
      }
    } else if (key == "f" || key == "p") {
      poly.clear();
      for (absl::string_view tok :
           absl::StrSplit(rest, absl::ByAnyChar(" \t"), absl::SkipEmpty())) {
        const absl::string_view first = tok.substr(0, tok.find('/'));
        int64_t idx;
        if (!absl::SimpleAtoi(first, &idx) || idx == 0) {
          return Invalid(name, absl::StrCat(where(), ": malformed index '", tok, "'"));
        }
        const int64_t nv = static_cast<int64_t>(d.vertices.size());
        const int64_t resolved = idx < 0 ? nv + idx : idx - 1;
        if (resolved < 0 || resolved > std::numeric_limits<int>::max()) {
          return Invalid(name, absl::StrCat(where(), ": index ", idx, " out of range"));
        }
        if (resolved >= nv) pending.emplace_back(line_no, resolved);
        poly.push_back(static_cast<int>(resolved));
      }
      if (key == "f") {
        if (poly.size() < 3)
          return Invalid(name, absl::StrCat(where(), ": face with < 3 vertices"));
        for (size_t k = 1; k + 1 < poly.size(); ++k) {
          if (static_cast<int64_t>(d.triangles.size()) >= limits.max_faces) {
            return Invalid(name, absl::StrCat("faces exceed the limit of ", limits.max_faces));
          }
          d.triangles.emplace_back(poly[0], poly[k], poly[k + 1]);
          d.face_groups.push_back(current);
        }
      } else {
        for (int p : poly) {
          d.points.push_back(p);
          d.point_groups.push_back(current);
        }
      }
    } else if (key == "g" || key == "usemtl" || key == "o") {
      const int kind = key == "g" ? 0 : key == "usemtl" ? 1 : 2;
      // "g a b" puts faces in several groups; the first name is the part.
      const std::string group(rest.substr(0, rest.find_first_of(" \t")));
      if (group.empty() || (kind == 0 && group == "default")) {
        current[kind] = -1;
      } else {
        auto it = ids[kind].find(group);
        if (it == ids[kind].end()) {
          it = ids[kind].emplace(group, static_cast<int>(d.names[kind].size())).first;
          d.names[kind].push_back(group);
        }
        current[kind] = it->second;
      }
    }
    // vt, s, mtllib, l and others carry nothing we keep.
  }
  for (const auto& [line, idx] : pending) {
    if (idx >= static_cast<int64_t>(d.vertices.size())) {
      return Invalid(name, absl::StrCat("line ", line, ": index ", idx + 1, " outside [1, ",
                                        d.vertices.size(), "]"));
    }
  }
  return d;
}

// Turns the group ids of the chosen kind into labels and part names. Part comments, when
// present, fix the label of each name; otherwise labels follow first appearance.
void ObjLabels(const ObjData& d, const std::vector<std::array<int, 3>>& groups,
               std::vector<int>* labels, std::vector<std::string>* part_names) {
  int kind = -1;
  for (int k = 0; k < 3 && kind < 0; ++k) {
    for (const auto& g : groups) {
      if (g[k] >= 0) {
        kind = k;
        break;
      }
    }
  }
  if (kind < 0) return;
  const std::vector<std::string>& names = d.names[kind];
  std::vector<int> remap(names.size());
  std::map<std::string, int> by_comment;
  for (const auto& [label, part] : d.part_comments) by_comment[part] = label;
  int max_label = -1;
  for (const auto& [label, part] : d.part_comments) max_label = std::max(max_label, label);
  part_names->assign(max_label + 1, "");
  for (const auto& [label, part] : d.part_comments) (*part_names)[label] = part;
  for (size_t i = 0; i < names.size(); ++i) {
    auto it = by_comment.find(names[i]);
    if (it != by_comment.end()) {
      remap[i] = it->second;
    } else {
      remap[i] = static_cast<int>(part_names->size());
      part_names->push_back(names[i]);
    }
  }
  labels->reserve(groups.size());
  for (const auto& g : groups) labels->push_back(g[kind] < 0 ? -1 : remap[g[kind]]);
}

std::string ObjVertices(const std::vector<Eigen::Vector3f>& vertices, const char* key) {
  std::string out;
  out.reserve(vertices.size() * 36);
  for (const auto& v : vertices) {
    out += key;
    for (int k = 0; k < 3; ++k) {
      out.push_back(' ');
      AppendFloat(&out, v[k]);
    }
    out.push_back('\n');
  }
  return out;
}

std::string ObjPartComments(const std::vector<std::string>& part_names) {
  std::string out = "# negrasp geometry, metres\n";
  for (size_t l = 0; l < part_names.size(); ++l) {
    absl::StrAppend(&out, "# part ", l, " ", SafeName(part_names[l], static_cast<int>(l)), "\n");
  }
  return out;
}

// Emits "g"/"usemtl" whenever the label changes, so element order is kept.
void ObjGroupSwitch(std::string* out, int label, const std::vector<std::string>& part_names) {
  if (label < 0) {
    *out += "g default\n";
    return;
  }
  const std::string name = SafeName(
      label < static_cast<int>(part_names.size()) ? part_names[label] : std::string(), label);
  absl::StrAppend(out, "g ", name, "\nusemtl ", name, "\n");
}

}  // namespace

absl::StatusOr<TriangleMesh> ParseMeshObj(const std::string& text, const std::string& name,
                                          const ReadLimits& limits) {
  ASSIGN_OR_RETURN(ObjData d, ParseObj(text, name, limits));
  TriangleMesh mesh;
  mesh.vertices = std::move(d.vertices);
  mesh.triangles = std::move(d.triangles);
  ObjLabels(d, d.face_groups, &mesh.face_labels, &mesh.part_names);
  RETURN_IF_ERROR(ValidateMesh(mesh));
  return mesh;
}

absl::StatusOr<TriangleMesh> ReadMeshObj(const std::string& path, const ReadLimits& limits) {
  ASSIGN_OR_RETURN(std::string bytes, ReadFileBytes(path));
  return ParseMeshObj(bytes, path, limits);
}

absl::Status WriteMeshObj(const std::string& path, const TriangleMesh& mesh) {
  RETURN_IF_ERROR(ValidateMesh(mesh));
  std::string out = ObjPartComments(mesh.part_names);
  out += ObjVertices(mesh.vertices, "v");
  int current = -2;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.has_labels() && mesh.face_labels[t] != current) {
      current = mesh.face_labels[t];
      ObjGroupSwitch(&out, current, mesh.part_names);
    }
    const Eigen::Vector3i& f = mesh.triangles[t];
    absl::StrAppend(&out, "f ", f[0] + 1, " ", f[1] + 1, " ", f[2] + 1, "\n");
  }
  return WriteFileBytes(path, out);
}

absl::StatusOr<PointCloud> ParsePointCloudObj(const std::string& text, const std::string& name,
                                              const ReadLimits& limits) {
  ASSIGN_OR_RETURN(ObjData d, ParseObj(text, name, limits));
  PointCloud cloud;
  cloud.points = std::move(d.vertices);
  if (d.normals.size() == cloud.points.size()) cloud.normals = std::move(d.normals);
  std::vector<int> point_labels;
  ObjLabels(d, d.point_groups, &point_labels, &cloud.part_names);
  if (!point_labels.empty()) {
    cloud.labels.assign(cloud.points.size(), -1);
    for (size_t i = 0; i < d.points.size(); ++i) cloud.labels[d.points[i]] = point_labels[i];
  }
  RETURN_IF_ERROR(ValidatePointCloud(cloud));
  return cloud;
}

absl::Status WritePointCloudObj(const std::string& path, const PointCloud& cloud) {
  RETURN_IF_ERROR(ValidatePointCloud(cloud));
  std::string out = ObjPartComments(cloud.part_names);
  out += ObjVertices(cloud.points, "v");
  if (cloud.has_normals()) out += ObjVertices(cloud.normals, "vn");
  if (cloud.has_labels()) {
    int current = -2;
    for (size_t i = 0; i < cloud.points.size(); ++i) {
      if (cloud.labels[i] != current) {
        current = cloud.labels[i];
        ObjGroupSwitch(&out, current, cloud.part_names);
      }
      absl::StrAppend(&out, "p ", i + 1, "\n");
    }
  }
  return WriteFileBytes(path, out);
}

}  // namespace negrasp::geometry
