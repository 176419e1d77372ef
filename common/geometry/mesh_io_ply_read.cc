// The PLY reader (ASCII and binary little-endian) of mesh_io.h.
#include <algorithm>
#include <cmath>
#include <cstring>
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

using internal::Invalid;
using internal::ParsePartComment;
using internal::ReadFileBytes;

enum class PlyType { kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64 };

bool ParsePlyType(absl::string_view s, PlyType* t) {
  static const std::pair<const char*, PlyType> kTypes[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUInt8},
      {"uint8", PlyType::kUInt8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUInt16},  {"uint16", PlyType::kUInt16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUInt32},     {"uint32", PlyType::kUInt32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const auto& [name, type] : kTypes) {
    if (s == name) {
      *t = type;
      return true;
    }
  }
  return false;
}

int PlyTypeSize(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUInt8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUInt16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUInt32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 1;
}

bool IsIntegral(PlyType t) { return t != PlyType::kFloat32 && t != PlyType::kFloat64; }

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::kUInt8;
  PlyType type = PlyType::kFloat32;
};

struct PlyElement {
  std::string name;
  int64_t count = 0;
  std::vector<PlyProperty> properties;
};

template <typename T>
double Load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

// Reads scalar values from the data section, ASCII or binary little-endian.
class PlyReader {
 public:
  PlyReader(absl::string_view data, bool binary, std::string name)
      : data_(data), binary_(binary), name_(std::move(name)) {}

  absl::Status Read(PlyType type, double* value) {
    if (binary_) {
      const int size = PlyTypeSize(type);
      if (pos_ + size > data_.size()) return Invalid(name_, "truncated binary data");
      const char* p = data_.data() + pos_;
      pos_ += size;
      switch (type) {
        case PlyType::kInt8:
          *value = Load<int8_t>(p);
          break;
        case PlyType::kUInt8:
          *value = Load<uint8_t>(p);
          break;
        case PlyType::kInt16:
          *value = Load<int16_t>(p);
          break;
        case PlyType::kUInt16:
          *value = Load<uint16_t>(p);
          break;
        case PlyType::kInt32:
          *value = Load<int32_t>(p);
          break;
        case PlyType::kUInt32:
          *value = Load<uint32_t>(p);
          break;
        case PlyType::kFloat32:
          *value = Load<float>(p);
          break;
        case PlyType::kFloat64:
          *value = Load<double>(p);
          break;
      }
      return absl::OkStatus();
    }
    while (pos_ < data_.size() && absl::ascii_isspace(static_cast<unsigned char>(data_[pos_]))) {
      ++pos_;
    }
    if (pos_ >= data_.size()) return Invalid(name_, "truncated ASCII data");
    const size_t start = pos_;
    while (pos_ < data_.size() && !absl::ascii_isspace(static_cast<unsigned char>(data_[pos_]))) {
      ++pos_;
    }
    const absl::string_view token = data_.substr(start, pos_ - start);
    if (!absl::SimpleAtod(token, value)) {
      return Invalid(name_, absl::StrCat("malformed number '", token, "'"));
    }
    if (IsIntegral(type) && std::isfinite(*value) && *value != std::floor(*value)) {
      return Invalid(name_,
                     absl::StrCat("non-integer value '", token, "' for an integer property"));
    }
    return absl::OkStatus();
  }

  size_t remaining() const { return data_.size() - pos_; }

 private:
  absl::string_view data_;
  bool binary_;
  std::string name_;
  size_t pos_ = 0;
};

struct PlyData {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;
  std::vector<int> vertex_labels;
  std::vector<Eigen::Vector3i> triangles;
  std::vector<int> face_labels;
  std::vector<std::string> part_names;
};

absl::Status CheckLabelValue(double v, const std::string& name, const char* what, int64_t i) {
  if (!std::isfinite(v) || v < -1 || v > 1e9 || v != std::floor(v)) {
    return Invalid(name, absl::StrCat(what, " ", i, " has invalid label ", v));
  }
  return absl::OkStatus();
}

absl::StatusOr<PlyData> ParsePly(absl::string_view bytes, const std::string& name,
                                 const ReadLimits& limits) {
  // Header: lines up to "end_header".
  size_t pos = 0;
  auto next_line = [&](absl::string_view* line) {
    if (pos >= bytes.size()) return false;
    size_t end = bytes.find('\n', pos);
    if (end == absl::string_view::npos) end = bytes.size();
    *line = absl::StripTrailingAsciiWhitespace(bytes.substr(pos, end - pos));
    pos = std::min(bytes.size(), end + 1);
    return true;
  };
  absl::string_view line;
  if (!next_line(&line) || line != "ply") return Invalid(name, "not a PLY file (no 'ply' magic)");
  bool binary = false, have_format = false, ended = false;
  std::vector<PlyElement> elements;
  std::map<int, std::string> part_comments;
  while (next_line(&line)) {
    std::vector<absl::string_view> tok = absl::StrSplit(line, ' ', absl::SkipWhitespace());
    if (tok.empty()) continue;
    if (tok[0] == "end_header") {
      ended = true;
      break;
    }
    if (tok[0] == "format") {
      if (tok.size() < 2) return Invalid(name, "malformed format line");
      if (tok[1] == "ascii") {
        binary = false;
      } else if (tok[1] == "binary_little_endian") {
        binary = true;
      } else {
        return Invalid(name, absl::StrCat("unsupported PLY format '", tok[1], "'"));
      }
      have_format = true;
    } else if (tok[0] == "comment") {
      int label;
      std::string part;
      absl::string_view rest = line.substr(std::min(line.size(), size_t{7}));
      if (ParsePartComment(rest, &label, &part)) part_comments[label] = part;
    } else if (tok[0] == "obj_info") {
    } else if (tok[0] == "element") {
      int64_t count;
      if (tok.size() != 3 || !absl::SimpleAtoi(tok[2], &count) || count < 0) {
        return Invalid(name, absl::StrCat("malformed element line '", line, "'"));
      }
      elements.push_back({std::string(tok[1]), count, {}});
    } else if (tok[0] == "property") {
      if (elements.empty()) return Invalid(name, "property before any element");
      PlyProperty prop;
      if (tok.size() == 5 && tok[1] == "list") {
        prop.is_list = true;
        if (!ParsePlyType(tok[2], &prop.count_type) || !ParsePlyType(tok[3], &prop.type) ||
            !IsIntegral(prop.count_type)) {
          return Invalid(name, absl::StrCat("bad list property '", line, "'"));
        }
        prop.name = std::string(tok[4]);
      } else if (tok.size() == 3) {
        if (!ParsePlyType(tok[1], &prop.type)) {
          return Invalid(name, absl::StrCat("unknown property type in '", line, "'"));
        }
        prop.name = std::string(tok[2]);
      } else {
        return Invalid(name, absl::StrCat("malformed property line '", line, "'"));
      }
      elements.back().properties.push_back(prop);
    } else {
      return Invalid(name, absl::StrCat("unexpected header line '", line, "'"));
    }
  }
  if (!ended) return Invalid(name, "truncated header (no end_header)");
  if (!have_format) return Invalid(name, "header has no format line");

  PlyData out;
  PlyReader reader(bytes.substr(pos), binary, name);
  for (const PlyElement& el : elements) {
    const bool is_vertex = el.name == "vertex";
    const bool is_face = el.name == "face";
    if (is_vertex && el.count > limits.max_vertices) {
      return Invalid(name,
                     absl::StrCat(el.count, " vertices exceed the limit of ", limits.max_vertices));
    }
    if (is_face && el.count > limits.max_faces) {
      return Invalid(name, absl::StrCat(el.count, " faces exceed the limit of ", limits.max_faces));
    }
    // Never reserve more items than the remaining bytes could hold.
    const int64_t reservable =
        std::min<int64_t>(el.count, static_cast<int64_t>(reader.remaining()));
    int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, ilabel = -1, iindices = -1;
    for (int p = 0; p < static_cast<int>(el.properties.size()); ++p) {
      const std::string& n = el.properties[p].name;
      if (el.properties[p].is_list) {
        if (n == "vertex_indices" || n == "vertex_index") iindices = p;
        continue;
      }
      if (n == "x") ix = p;
      if (n == "y") iy = p;
      if (n == "z") iz = p;
      if (n == "nx") inx = p;
      if (n == "ny") iny = p;
      if (n == "nz") inz = p;
      if (n == "label") ilabel = p;
    }
    if (is_vertex) {
      if (ix < 0 || iy < 0 || iz < 0) return Invalid(name, "vertex element lacks x, y or z");
      out.vertices.reserve(reservable);
      if (inx >= 0 && iny >= 0 && inz >= 0) out.normals.reserve(reservable);
      if (ilabel >= 0) out.vertex_labels.reserve(reservable);
    }
    if (is_face) {
      if (iindices < 0) return Invalid(name, "face element lacks vertex_indices");
      out.triangles.reserve(reservable);
    }
    std::vector<double> scalars(el.properties.size(), 0.0);
    std::vector<int> poly;
    for (int64_t i = 0; i < el.count; ++i) {
      for (size_t p = 0; p < el.properties.size(); ++p) {
        const PlyProperty& prop = el.properties[p];
        if (!prop.is_list) {
          RETURN_IF_ERROR(reader.Read(prop.type, &scalars[p]));
          continue;
        }
        double count;
        RETURN_IF_ERROR(reader.Read(prop.count_type, &count));
        if (!(count >= 0) || count > 65536) {
          return Invalid(name, absl::StrCat(el.name, " ", i, ": bad list length ", count));
        }
        const bool keep = is_face && static_cast<int>(p) == iindices;
        if (keep) poly.clear();
        for (int k = 0; k < static_cast<int>(count); ++k) {
          double v;
          RETURN_IF_ERROR(reader.Read(prop.type, &v));
          if (keep) {
            if (!(v >= 0) || v >= static_cast<double>(out.vertices.size()) || v != std::floor(v)) {
              return Invalid(name, absl::StrCat("face ", i, " index ", v, " outside [0, ",
                                                out.vertices.size(), ")"));
            }
            poly.push_back(static_cast<int>(v));
          }
        }
      }
      if (is_vertex) {
        const Eigen::Vector3f v(static_cast<float>(scalars[ix]), static_cast<float>(scalars[iy]),
                                static_cast<float>(scalars[iz]));
        if (!v.allFinite()) return Invalid(name, absl::StrCat("vertex ", i, " is not finite"));
        out.vertices.push_back(v);
        if (inx >= 0 && iny >= 0 && inz >= 0) {
          const Eigen::Vector3f n(static_cast<float>(scalars[inx]),
                                  static_cast<float>(scalars[iny]),
                                  static_cast<float>(scalars[inz]));
          if (!n.allFinite()) return Invalid(name, absl::StrCat("normal ", i, " is not finite"));
          out.normals.push_back(n);
        }
        if (ilabel >= 0) {
          RETURN_IF_ERROR(CheckLabelValue(scalars[ilabel], name, "vertex", i));
          out.vertex_labels.push_back(static_cast<int>(scalars[ilabel]));
        }
      } else if (is_face) {
        if (poly.size() < 3) return Invalid(name, absl::StrCat("face ", i, " has < 3 vertices"));
        int label = -1;
        if (ilabel >= 0) {
          RETURN_IF_ERROR(CheckLabelValue(scalars[ilabel], name, "face", i));
          label = static_cast<int>(scalars[ilabel]);
        }
        for (size_t k = 1; k + 1 < poly.size(); ++k) {
          if (static_cast<int64_t>(out.triangles.size()) >= limits.max_faces) {
            return Invalid(name, absl::StrCat("triangles exceed the limit of ", limits.max_faces));
          }
          out.triangles.emplace_back(poly[0], poly[k], poly[k + 1]);
          if (ilabel >= 0) out.face_labels.push_back(label);
        }
      }
    }
  }
  int max_label = -1;
  for (int l : out.vertex_labels) max_label = std::max(max_label, l);
  for (int l : out.face_labels) max_label = std::max(max_label, l);
  for (const auto& [label, part] : part_comments) max_label = std::max(max_label, label);
  if (!part_comments.empty()) {
    out.part_names.resize(max_label + 1);
    for (const auto& [label, part] : part_comments) out.part_names[label] = part;
  }
  return out;
}

}  // namespace

absl::StatusOr<TriangleMesh> ParseMeshPly(const std::string& bytes, const std::string& name,
                                          const ReadLimits& limits) {
  ASSIGN_OR_RETURN(PlyData d, ParsePly(bytes, name, limits));
  TriangleMesh mesh;
  mesh.vertices = std::move(d.vertices);
  mesh.triangles = std::move(d.triangles);
  mesh.face_labels = std::move(d.face_labels);
  mesh.part_names = std::move(d.part_names);
  RETURN_IF_ERROR(ValidateMesh(mesh));
  return mesh;
}

absl::StatusOr<TriangleMesh> ReadMeshPly(const std::string& path, const ReadLimits& limits) {
  ASSIGN_OR_RETURN(std::string bytes, ReadFileBytes(path));
  return ParseMeshPly(bytes, path, limits);
}

absl::StatusOr<PointCloud> ParsePointCloudPly(const std::string& bytes, const std::string& name,
                                              const ReadLimits& limits) {
  ASSIGN_OR_RETURN(PlyData d, ParsePly(bytes, name, limits));
  PointCloud cloud;
  cloud.points = std::move(d.vertices);
  cloud.normals = std::move(d.normals);
  cloud.labels = std::move(d.vertex_labels);
  cloud.part_names = std::move(d.part_names);
  RETURN_IF_ERROR(ValidatePointCloud(cloud));
  return cloud;
}

}  // namespace negrasp::geometry
