#include "common/geometry/mesh_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "common/status/status_macros.h"

namespace negrasp::geometry {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "binary PLY I/O assumes a little-endian host");

absl::Status Invalid(const std::string& name, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat(name, ": ", what));
}

absl::StatusOr<std::string> ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return absl::DataLossError(absl::StrCat("error reading ", path));
  return ss.str();
}

absl::Status WriteFileBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return absl::PermissionDeniedError(absl::StrCat("cannot write ", path));
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) return absl::DataLossError(absl::StrCat("error writing ", path));
  return absl::OkStatus();
}

std::string Extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos) return "";
  return absl::AsciiStrToLower(path.substr(dot + 1));
}

std::string SafeName(const std::string& name, int label) {
  std::string out = name.empty() ? absl::StrCat("part_", label) : name;
  for (char& c : out) {
    if (absl::ascii_isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return out;
}

// "part <label> <name>" (the text after "comment" in PLY, after "#" in OBJ).
bool ParsePartComment(absl::string_view text, int* label, std::string* name) {
  std::vector<absl::string_view> parts = absl::StrSplit(text, ' ', absl::SkipWhitespace());
  if (parts.size() != 3 || parts[0] != "part") return false;
  if (!absl::SimpleAtoi(parts[1], label) || *label < 0 || *label > 1'000'000) return false;
  *name = std::string(parts[2]);
  return true;
}

void AppendFloat(std::string* out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  out->append(buf);
}

// ------------------------------------------------------------------------------------------
// PLY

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
    case PlyType::kUInt8: return 1;
    case PlyType::kInt16:
    case PlyType::kUInt16: return 2;
    case PlyType::kInt32:
    case PlyType::kUInt32:
    case PlyType::kFloat32: return 4;
    case PlyType::kFloat64: return 8;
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
        case PlyType::kInt8: *value = Load<int8_t>(p); break;
        case PlyType::kUInt8: *value = Load<uint8_t>(p); break;
        case PlyType::kInt16: *value = Load<int16_t>(p); break;
        case PlyType::kUInt16: *value = Load<uint16_t>(p); break;
        case PlyType::kInt32: *value = Load<int32_t>(p); break;
        case PlyType::kUInt32: *value = Load<uint32_t>(p); break;
        case PlyType::kFloat32: *value = Load<float>(p); break;
        case PlyType::kFloat64: *value = Load<double>(p); break;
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

// ------------------------------------------------------------------------------------------
// OBJ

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

// ---- Meshes ----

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

absl::StatusOr<TriangleMesh> ReadMeshPly(const std::string& path, const ReadLimits& limits) {
  ASSIGN_OR_RETURN(std::string bytes, ReadFileBytes(path));
  return ParseMeshPly(bytes, path, limits);
}

absl::StatusOr<TriangleMesh> ReadMeshObj(const std::string& path, const ReadLimits& limits) {
  ASSIGN_OR_RETURN(std::string bytes, ReadFileBytes(path));
  return ParseMeshObj(bytes, path, limits);
}

absl::StatusOr<TriangleMesh> ReadMesh(const std::string& path, const ReadLimits& limits) {
  const std::string ext = Extension(path);
  if (ext == "ply") return ReadMeshPly(path, limits);
  if (ext == "obj") return ReadMeshObj(path, limits);
  return absl::InvalidArgumentError(absl::StrCat(path, ": unknown mesh extension '", ext, "'"));
}

absl::Status WriteMeshPly(const std::string& path, const TriangleMesh& mesh, PlyFormat format) {
  RETURN_IF_ERROR(ValidateMesh(mesh));
  return WriteFileBytes(path, PlyMeshBytes(mesh, nullptr, format));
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

absl::Status WriteMesh(const std::string& path, const TriangleMesh& mesh) {
  const std::string ext = Extension(path);
  if (ext == "ply") return WriteMeshPly(path, mesh);
  if (ext == "obj") return WriteMeshObj(path, mesh);
  return absl::InvalidArgumentError(absl::StrCat(path, ": unknown mesh extension '", ext, "'"));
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

// ---- Point clouds ----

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

absl::Status WritePointCloud(const std::string& path, const PointCloud& cloud) {
  const std::string ext = Extension(path);
  if (ext == "ply") return WritePointCloudPly(path, cloud);
  if (ext == "obj") return WritePointCloudObj(path, cloud);
  return absl::InvalidArgumentError(
      absl::StrCat(path, ": unknown point cloud extension '", ext, "'"));
}

}  // namespace negrasp::geometry
