#include "common/dataset/dataset.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "absl/strings/str_cat.h"
#include "common/hand/link_names.h"
#include "common/status/status_macros.h"
#include "nlohmann/json.hpp"

namespace negrasp::dataset {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr char kMagic[8] = {'N', 'G', 'D', 'S', 'B', 'I', 'N', '\0'};
constexpr uint32_t kKindObjects = 1;
constexpr uint32_t kKindGrasps = 2;
constexpr size_t kHeaderBytes = 32;
// Upper bounds that keep a corrupt length field from allocating gigabytes.
constexpr uint32_t kMaxString = 1u << 20;
constexpr uint32_t kMaxVector = 1u << 26;

bool HostIsLittleEndian() {
  const uint16_t probe = 1;
  uint8_t first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

// zlib's crc32 is the IEEE CRC-32 (reflected 0xEDB88320, initial and final xor 0xFFFFFFFF) that
// the committed files carry.
uint32_t Crc32(const std::string& data) {
  return static_cast<uint32_t>(
      crc32_z(crc32_z(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(data.data()), data.size()));
}

// Appends little-endian values (the host is checked to be little-endian before use).
class ByteWriter {
 public:
  template <typename T>
  void Put(T value) {
    char buf[sizeof(T)];
    std::memcpy(buf, &value, sizeof(T));
    out_.append(buf, sizeof(T));
  }
  void PutString(const std::string& s) {
    Put<uint32_t>(static_cast<uint32_t>(s.size()));
    out_.append(s);
  }
  template <typename T>
  void PutArray(const T* data, size_t n) {
    out_.append(reinterpret_cast<const char*>(data), n * sizeof(T));
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Bounds-checked reader; every failure names the file and the byte offset.
class ByteReader {
 public:
  ByteReader(const std::string& data, std::string file) : data_(data), file_(std::move(file)) {}

  template <typename T>
  absl::Status Get(T* value) {
    RETURN_IF_ERROR(Need(sizeof(T)));
    std::memcpy(value, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return absl::OkStatus();
  }
  absl::Status GetString(std::string* s) {
    uint32_t n = 0;
    RETURN_IF_ERROR(Get(&n));
    if (n > kMaxString) return Error(absl::StrCat("string length ", n, " is implausible"));
    RETURN_IF_ERROR(Need(n));
    s->assign(data_.data() + pos_, n);
    pos_ += n;
    return absl::OkStatus();
  }
  absl::Status GetLength(uint32_t* n) {
    RETURN_IF_ERROR(Get(n));
    if (*n > kMaxVector) return Error(absl::StrCat("vector length ", *n, " is implausible"));
    return absl::OkStatus();
  }
  template <typename T>
  absl::Status GetArray(T* data, size_t n) {
    RETURN_IF_ERROR(Need(n * sizeof(T)));
    std::memcpy(data, data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return absl::OkStatus();
  }
  bool AtEnd() const { return pos_ == data_.size(); }
  absl::Status Error(const std::string& what) const {
    return absl::DataLossError(absl::StrCat(file_, ": ", what, " at payload byte ", pos_));
  }

 private:
  absl::Status Need(size_t n) const {
    if (data_.size() - pos_ < n) {
      return Error(
          absl::StrCat("truncated record (need ", n, " bytes, ", data_.size() - pos_, " left)"));
    }
    return absl::OkStatus();
  }
  const std::string& data_;
  std::string file_;
  size_t pos_ = 0;
};

absl::Status WriteFile(const fs::path& path, const std::string& bytes) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return absl::PermissionDeniedError(absl::StrCat("cannot write ", tmp.string()));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) return absl::DataLossError(absl::StrCat("short write to ", tmp.string()));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) return absl::InternalError(absl::StrCat("rename to ", path.string(), ": ", ec.message()));
  return absl::OkStatus();
}

absl::StatusOr<std::string> ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("dataset file missing: ", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string FrameBinary(uint32_t kind, uint64_t count, const std::string& payload) {
  ByteWriter w;
  w.PutArray(kMagic, 8);
  w.Put<uint32_t>(kFormatVersion);
  w.Put<uint32_t>(kind);
  w.Put<uint64_t>(count);
  w.Put<uint64_t>(payload.size());
  std::string out = std::move(w.bytes());
  out += payload;
  ByteWriter crc;
  crc.Put<uint32_t>(Crc32(payload));
  out += crc.bytes();
  return out;
}

// Checks the header and checksum of a binary file and returns its payload and record count.
absl::Status UnframeBinary(const std::string& file, const std::string& bytes, uint32_t kind,
                           std::string* payload, uint64_t* count) {
  if (bytes.size() < kHeaderBytes + 4) {
    return absl::DataLossError(absl::StrCat(file, ": truncated file (", bytes.size(),
                                            " bytes, header needs ", kHeaderBytes + 4, ")"));
  }
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) {
    return absl::DataLossError(absl::StrCat(file, ": bad magic, not a negrasp dataset file"));
  }
  uint32_t version, file_kind;
  uint64_t payload_bytes;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&file_kind, bytes.data() + 12, 4);
  std::memcpy(count, bytes.data() + 16, 8);
  std::memcpy(&payload_bytes, bytes.data() + 24, 8);
  if (version != kFormatVersion) {
    return absl::FailedPreconditionError(absl::StrCat(
        file, ": format version ", version, ", this build reads version ", kFormatVersion));
  }
  if (file_kind != kind) {
    return absl::DataLossError(absl::StrCat(file, ": file kind ", file_kind, ", expected ", kind));
  }
  if (bytes.size() != kHeaderBytes + payload_bytes + 4) {
    return absl::DataLossError(absl::StrCat(file, ": size ", bytes.size(),
                                            " bytes does not match header (payload ", payload_bytes,
                                            " bytes): truncated or padded"));
  }
  payload->assign(bytes, kHeaderBytes, payload_bytes);
  uint32_t stored_crc;
  std::memcpy(&stored_crc, bytes.data() + kHeaderBytes + payload_bytes, 4);
  if (Crc32(*payload) != stored_crc) {
    return absl::DataLossError(absl::StrCat(file, ": checksum mismatch (corrupt payload)"));
  }
  return absl::OkStatus();
}

// Object layout: id, category, u32 n_parts + strings, u8 split, u32 P, P×3 f32 points,
// P×3 f32 normals, P i32 labels.
void WriteObject(const ObjectRecord& o, ByteWriter* w) {
  w->PutString(o.id);
  w->PutString(o.category);
  w->Put<uint32_t>(static_cast<uint32_t>(o.part_names.size()));
  for (const auto& p : o.part_names) w->PutString(p);
  w->Put<uint8_t>(static_cast<uint8_t>(o.split));
  w->Put<uint32_t>(static_cast<uint32_t>(o.points.size()));
  w->PutArray(o.points.data()->data(), o.points.size() * 3);
  w->PutArray(o.normals.data()->data(), o.normals.size() * 3);
  w->PutArray(o.labels.data(), o.labels.size());
}

absl::Status ReadObject(ByteReader* r, ObjectRecord* o) {
  RETURN_IF_ERROR(r->GetString(&o->id));
  RETURN_IF_ERROR(r->GetString(&o->category));
  uint32_t n = 0;
  RETURN_IF_ERROR(r->GetLength(&n));
  o->part_names.resize(n);
  for (auto& p : o->part_names) RETURN_IF_ERROR(r->GetString(&p));
  uint8_t split = 0;
  RETURN_IF_ERROR(r->Get(&split));
  if (split > 1) return r->Error(absl::StrCat("object ", o->id, ": bad split ", int{split}));
  o->split = static_cast<Split>(split);
  uint32_t p = 0;
  RETURN_IF_ERROR(r->GetLength(&p));
  o->points.resize(p);
  o->normals.resize(p);
  o->labels.resize(p);
  RETURN_IF_ERROR(r->GetArray(o->points.data()->data(), size_t{p} * 3));
  RETURN_IF_ERROR(r->GetArray(o->normals.data()->data(), size_t{p} * 3));
  RETURN_IF_ERROR(r->GetArray(o->labels.data(), p));
  return absl::OkStatus();
}

// Grasp layout: object_id, 28 f32 pose, 8 × (3 f32 xyz, f32 occupied, i32 link), u32 n + n f32
// clearance, u32 m + m i32 touched, 17 i32 link parts, f32 penetration, i32 stable,
// i32 target_part.
void WriteGrasp(const GraspRecord& g, ByteWriter* w) {
  w->PutString(g.object_id);
  w->PutArray(g.pose.data(), kPoseDim);
  for (const ContactSlot& c : g.contacts) {
    w->PutArray(c.xyz.data(), 3);
    w->Put<float>(c.occupied);
    w->Put<int32_t>(c.link);
  }
  w->Put<uint32_t>(static_cast<uint32_t>(g.part_clearance_m.size()));
  w->PutArray(g.part_clearance_m.data(), g.part_clearance_m.size());
  w->Put<uint32_t>(static_cast<uint32_t>(g.touched_parts.size()));
  w->PutArray(g.touched_parts.data(), g.touched_parts.size());
  w->PutArray(g.link_contact_part.data(), kNumLinks);
  w->Put<float>(g.penetration_m);
  w->Put<int32_t>(g.stable);
  w->Put<int32_t>(g.target_part);
}

absl::Status ReadGrasp(ByteReader* r, GraspRecord* g) {
  RETURN_IF_ERROR(r->GetString(&g->object_id));
  RETURN_IF_ERROR(r->GetArray(g->pose.data(), kPoseDim));
  for (ContactSlot& c : g->contacts) {
    RETURN_IF_ERROR(r->GetArray(c.xyz.data(), 3));
    RETURN_IF_ERROR(r->Get(&c.occupied));
    RETURN_IF_ERROR(r->Get(&c.link));
  }
  uint32_t n = 0;
  RETURN_IF_ERROR(r->GetLength(&n));
  g->part_clearance_m.resize(n);
  RETURN_IF_ERROR(r->GetArray(g->part_clearance_m.data(), n));
  RETURN_IF_ERROR(r->GetLength(&n));
  g->touched_parts.resize(n);
  RETURN_IF_ERROR(r->GetArray(g->touched_parts.data(), n));
  RETURN_IF_ERROR(r->GetArray(g->link_contact_part.data(), kNumLinks));
  RETURN_IF_ERROR(r->Get(&g->penetration_m));
  RETURN_IF_ERROR(r->Get(&g->stable));
  RETURN_IF_ERROR(r->Get(&g->target_part));
  return absl::OkStatus();
}

json InstructionToJson(const InstructionRecord& in) {
  return json{{"grasp_index", in.grasp_index},
              {"object_id", in.object_id},
              {"text", in.text},
              {"kind", InstructionKindName(in.kind)},
              {"forbidden_part", in.forbidden_part},
              {"target_parts", in.target_parts},
              {"intent", in.intent},
              {"tone", in.tone},
              {"clause_order", in.clause_order},
              {"expression", in.expression},
              {"has_reason", in.has_reason}};
}

absl::Status InstructionFromJson(const json& j, InstructionRecord* in) {
  try {
    in->grasp_index = j.at("grasp_index").get<int32_t>();
    in->object_id = j.at("object_id").get<std::string>();
    in->text = j.at("text").get<std::string>();
    const std::string kind = j.at("kind").get<std::string>();
    if (kind == "positive") {
      in->kind = InstructionKind::kPositive;
    } else if (kind == "negated") {
      in->kind = InstructionKind::kNegated;
    } else {
      return absl::DataLossError(absl::StrCat("unknown kind '", kind, "'"));
    }
    in->forbidden_part = j.at("forbidden_part").get<std::string>();
    in->target_parts = j.at("target_parts").get<std::vector<std::string>>();
    in->intent = j.value("intent", "");
    in->tone = j.value("tone", "");
    in->clause_order = j.value("clause_order", "");
    in->expression = j.value("expression", "");
    in->has_reason = j.value("has_reason", false);
  } catch (const json::exception& e) {
    return absl::DataLossError(e.what());
  }
  return absl::OkStatus();
}

std::string WriteJsonLines(const std::vector<InstructionRecord>& records) {
  std::string out;
  for (const auto& r : records) {
    out += InstructionToJson(r).dump();
    out += '\n';
  }
  return out;
}

absl::Status ReadJsonLines(const std::string& file, const std::string& text,
                           std::vector<InstructionRecord>* records) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) {
      return absl::DataLossError(absl::StrCat(file, ":", line_no, ": not a JSON object"));
    }
    InstructionRecord r;
    absl::Status s = InstructionFromJson(j, &r);
    if (!s.ok()) return absl::DataLossError(absl::StrCat(file, ":", line_no, ": ", s.message()));
    records->push_back(std::move(r));
  }
  if (!text.empty() && text.back() != '\n') {
    return absl::DataLossError(absl::StrCat(file, ": last line has no newline (truncated file)"));
  }
  return absl::OkStatus();
}

absl::Status ValidateInstructions(const Dataset& ds, const std::vector<InstructionRecord>& list,
                                  InstructionKind kind, const char* file) {
  for (size_t i = 0; i < list.size(); ++i) {
    const InstructionRecord& in = list[i];
    auto bad = [&](const std::string& what) {
      return absl::DataLossError(absl::StrCat(file, " record ", i, ": ", what));
    };
    if (in.kind != kind) return bad("wrong kind");
    if (in.grasp_index < 0 || in.grasp_index >= static_cast<int>(ds.grasps.size())) {
      return bad(absl::StrCat("grasp_index ", in.grasp_index, " out of range"));
    }
    if (ds.grasps[in.grasp_index].object_id != in.object_id) {
      return bad("object_id differs from its grasp's object");
    }
    if (in.text.empty()) return bad("empty text");
    if (kind == InstructionKind::kNegated && in.forbidden_part.empty()) {
      return bad("negated instruction without forbidden_part");
    }
    if (kind == InstructionKind::kPositive && !in.forbidden_part.empty()) {
      return bad("positive instruction with a forbidden_part");
    }
  }
  return absl::OkStatus();
}

// Reads a framed binary file of `kind` into `out`, one read_one per record.
template <typename Record, typename ReadOne>
absl::Status ReadFramed(const fs::path& path, uint32_t kind, ReadOne read_one,
                        std::vector<Record>* out) {
  const std::string file = path.string();
  ASSIGN_OR_RETURN(std::string bytes, ReadFile(path));
  std::string payload;
  uint64_t count = 0;
  RETURN_IF_ERROR(UnframeBinary(file, bytes, kind, &payload, &count));
  ByteReader r(payload, file);
  if (count > kMaxVector) return r.Error("implausible record count");
  out->resize(count);
  for (auto& rec : *out) RETURN_IF_ERROR(read_one(&r, &rec));
  if (!r.AtEnd()) return r.Error("trailing bytes after the last record");
  return absl::OkStatus();
}

}  // namespace

const std::array<const char*, kNumLinks>& LinkNames() { return hand::kLinkNames; }

const char* SplitName(Split split) { return split == Split::kTrain ? "train" : "test"; }

absl::StatusOr<Split> ParseSplit(const std::string& name) {
  if (name == "train") return Split::kTrain;
  if (name == "test") return Split::kTest;
  return absl::InvalidArgumentError(absl::StrCat("unknown split '", name, "'"));
}

const char* InstructionKindName(InstructionKind kind) {
  return kind == InstructionKind::kPositive ? "positive" : "negated";
}

int Dataset::ObjectIndex(const std::string& id) const {
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::vector<int> PartPointCounts(const ObjectRecord& object) {
  std::vector<int> counts(object.part_names.size(), 0);
  for (int32_t l : object.labels) {
    if (l >= 0 && l < static_cast<int>(counts.size())) ++counts[l];
  }
  return counts;
}

absl::Status Dataset::Validate() const {
  std::unordered_map<std::string, int> index;
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObjectRecord& o = objects[i];
    auto bad = [&](const std::string& what) {
      return absl::DataLossError(absl::StrCat("objects.bin record ", i, " (", o.id, "): ", what));
    };
    if (o.id.empty()) return bad("empty id");
    if (!index.emplace(o.id, static_cast<int>(i)).second) return bad("duplicate id");
    if (o.part_names.empty()) return bad("no part names");
    if (o.normals.size() != o.points.size() || o.labels.size() != o.points.size()) {
      return bad(absl::StrCat("points/normals/labels sizes differ (", o.points.size(), "/",
                              o.normals.size(), "/", o.labels.size(), ")"));
    }
    for (size_t k = 0; k < o.labels.size(); ++k) {
      if (o.labels[k] < 0 || o.labels[k] >= static_cast<int>(o.part_names.size())) {
        return bad(absl::StrCat("label ", o.labels[k], " of point ", k, " out of range"));
      }
    }
  }
  for (size_t i = 0; i < grasps.size(); ++i) {
    const GraspRecord& g = grasps[i];
    auto bad = [&](const std::string& what) {
      return absl::DataLossError(absl::StrCat("grasps.bin record ", i, ": ", what));
    };
    auto it = index.find(g.object_id);
    if (it == index.end()) return bad(absl::StrCat("unknown object_id '", g.object_id, "'"));
    const int num_parts = static_cast<int>(objects[it->second].part_names.size());
    if (static_cast<int>(g.part_clearance_m.size()) != num_parts) {
      return bad(absl::StrCat("part_clearance_m has ", g.part_clearance_m.size(),
                              " entries, object has ", num_parts, " parts"));
    }
    for (float v : g.pose) {
      if (!std::isfinite(v)) return bad("non-finite pose");
    }
    for (const ContactSlot& c : g.contacts) {
      if (c.link < 0 || c.link > kNoLink) return bad(absl::StrCat("contact link ", c.link));
      if ((c.occupied > 0.5f) != (c.link != kNoLink)) {
        return bad("contact occupancy and link disagree");
      }
    }
    for (int32_t p : g.touched_parts) {
      if (p < 0 || p >= num_parts) return bad(absl::StrCat("touched part ", p, " out of range"));
    }
    for (int32_t p : g.link_contact_part) {
      if (p < -1 || p >= num_parts) return bad(absl::StrCat("link contact part ", p));
    }
    if (g.stable < -1 || g.stable > 1) return bad(absl::StrCat("stable ", g.stable));
    if (g.target_part < -1 || g.target_part >= num_parts) {
      return bad(absl::StrCat("target_part ", g.target_part));
    }
  }
  RETURN_IF_ERROR(
      ValidateInstructions(*this, positives, InstructionKind::kPositive, "positives.jsonl"));
  RETURN_IF_ERROR(
      ValidateInstructions(*this, neggrasp, InstructionKind::kNegated, "neggrasp.jsonl"));
  return absl::OkStatus();
}

absl::Status Dataset::Save(const std::string& dir) {
  if (!HostIsLittleEndian()) return absl::UnimplementedError("big-endian hosts are not supported");
  RETURN_IF_ERROR(Validate());
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    return absl::PermissionDeniedError(absl::StrCat("cannot create ", dir, ": ", ec.message()));

  ByteWriter objects_w;
  for (const auto& o : objects) WriteObject(o, &objects_w);
  ByteWriter grasps_w;
  for (const auto& g : grasps) WriteGrasp(g, &grasps_w);

  int64_t train_objects = 0, test_objects = 0;
  for (const auto& o : objects) (o.split == Split::kTrain ? train_objects : test_objects)++;
  manifest.format_version = kFormatVersion;
  manifest.counts["objects"] = static_cast<int64_t>(objects.size());
  manifest.counts["objects_train"] = train_objects;
  manifest.counts["objects_test"] = test_objects;
  manifest.counts["grasps"] = static_cast<int64_t>(grasps.size());
  manifest.counts["positives"] = static_cast<int64_t>(positives.size());
  manifest.counts["neggrasp"] = static_cast<int64_t>(neggrasp.size());

  json generator = json::parse(manifest.generator_json, nullptr, false);
  if (generator.is_discarded()) {
    return absl::InvalidArgumentError("manifest.generator_json is not valid JSON");
  }
  json m = {{"format_version", manifest.format_version},
            {"generator", generator},
            {"seed", manifest.seed},
            {"counts", manifest.counts},
            {"split", manifest.split},
            {"files",
             {{"objects", "objects.bin"},
              {"grasps", "grasps.bin"},
              {"positives", "positives.jsonl"},
              {"neggrasp", "neggrasp.jsonl"}}}};

  const fs::path root(dir);
  RETURN_IF_ERROR(WriteFile(root / "objects.bin",
                            FrameBinary(kKindObjects, objects.size(), objects_w.bytes())));
  RETURN_IF_ERROR(
      WriteFile(root / "grasps.bin", FrameBinary(kKindGrasps, grasps.size(), grasps_w.bytes())));
  RETURN_IF_ERROR(WriteFile(root / "positives.jsonl", WriteJsonLines(positives)));
  RETURN_IF_ERROR(WriteFile(root / "neggrasp.jsonl", WriteJsonLines(neggrasp)));
  // The manifest goes last: a directory with a manifest is complete.
  RETURN_IF_ERROR(WriteFile(root / "manifest.json", m.dump(2) + "\n"));
  return absl::OkStatus();
}

absl::StatusOr<Dataset> Dataset::Load(const std::string& dir) {
  if (!HostIsLittleEndian()) return absl::UnimplementedError("big-endian hosts are not supported");
  const fs::path root(dir);
  Dataset ds;

  ASSIGN_OR_RETURN(std::string manifest_text, ReadFile(root / "manifest.json"));
  json m = json::parse(manifest_text, nullptr, false);
  if (m.is_discarded() || !m.is_object()) {
    return absl::DataLossError(absl::StrCat((root / "manifest.json").string(), ": invalid JSON"));
  }
  try {
    ds.manifest.format_version = m.at("format_version").get<uint32_t>();
    if (ds.manifest.format_version != kFormatVersion) {
      return absl::FailedPreconditionError(
          absl::StrCat("manifest.json: format version ", ds.manifest.format_version,
                       ", this build reads version ", kFormatVersion));
    }
    ds.manifest.generator_json = m.value("generator", json::object()).dump();
    ds.manifest.seed = m.value("seed", uint64_t{0});
    ds.manifest.counts = m.at("counts").get<std::map<std::string, int64_t>>();
    ds.manifest.split = m.value("split", std::string("object-level"));
  } catch (const json::exception& e) {
    return absl::DataLossError(absl::StrCat("manifest.json: ", e.what()));
  }

  RETURN_IF_ERROR(ReadFramed(root / "objects.bin", kKindObjects, ReadObject, &ds.objects));
  RETURN_IF_ERROR(ReadFramed(root / "grasps.bin", kKindGrasps, ReadGrasp, &ds.grasps));

  for (auto [name, list] :
       {std::pair{"positives.jsonl", &ds.positives}, std::pair{"neggrasp.jsonl", &ds.neggrasp}}) {
    ASSIGN_OR_RETURN(std::string text, ReadFile(root / name));
    RETURN_IF_ERROR(ReadJsonLines((root / name).string(), text, list));
  }

  auto check_count = [&](const char* key, size_t actual) -> absl::Status {
    auto it = ds.manifest.counts.find(key);
    if (it != ds.manifest.counts.end() && it->second != static_cast<int64_t>(actual)) {
      return absl::DataLossError(absl::StrCat("manifest.json counts.", key, " = ", it->second,
                                              " but the files hold ", actual));
    }
    return absl::OkStatus();
  };
  RETURN_IF_ERROR(check_count("objects", ds.objects.size()));
  RETURN_IF_ERROR(check_count("grasps", ds.grasps.size()));
  RETURN_IF_ERROR(check_count("positives", ds.positives.size()));
  RETURN_IF_ERROR(check_count("neggrasp", ds.neggrasp.size()));
  RETURN_IF_ERROR(ds.Validate());
  return ds;
}

absl::Status SaveGraspRecords(const std::string& path, const std::vector<GraspRecord>& grasps) {
  if (!HostIsLittleEndian()) return absl::UnimplementedError("big-endian hosts are not supported");
  ByteWriter w;
  for (const auto& g : grasps) WriteGrasp(g, &w);
  return WriteFile(fs::path(path), FrameBinary(kKindGrasps, grasps.size(), w.bytes()));
}

absl::StatusOr<std::vector<GraspRecord>> LoadGraspRecords(const std::string& path) {
  if (!HostIsLittleEndian()) return absl::UnimplementedError("big-endian hosts are not supported");
  std::vector<GraspRecord> grasps;
  RETURN_IF_ERROR(ReadFramed(fs::path(path), kKindGrasps, ReadGrasp, &grasps));
  return grasps;
}

}  // namespace negrasp::dataset
