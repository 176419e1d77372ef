#pragma once
// The on-disk grasp dataset: part-labelled objects, ShadowHand grasps with their contact records,
// and the positive (DexGYS-style) and negated (NegGrasp, paper Appendix "Datasets") instructions
// built on them. It is the contract between the generator (tools/gen_dataset), the model trainer,
// the evaluator and the converters for real data (OakInk, DexGYSNet). In memory it is plain
// structs; on disk it is one directory:
//
//   DIR/manifest.json      format_version, generator config, seed, counts, split, file table
//   DIR/objects.bin        binary: every ObjectRecord (points, normals, per-point labels)
//   DIR/grasps.bin         binary: every GraspRecord (pose, contact slots, clearance, ...)
//   DIR/positives.jsonl    one InstructionRecord (kind "positive") per line
//   DIR/neggrasp.jsonl     one InstructionRecord (kind "negated") per line
//
// Binary files: a 32-byte header {magic "NGDSBIN\0" (8 bytes), u32 format_version, u32 kind
// (1 objects, 2 grasps), u64 record_count, u64 payload_bytes}, then the payload, then a u32
// CRC-32 (IEEE) of the payload. All numbers little-endian; floats IEEE-754 binary32; strings
// are u32 byte length + UTF-8 bytes; vectors are u32 length + elements. Record layouts are
// written out in dataset.cc (WriteObject / WriteGrasp). JSON-lines records carry the fields of
// InstructionRecord by the same names. Load() validates magic, version, sizes, the checksum,
// ranges (labels, links, indices) and cross references, and says which file and record failed.
//
//   Dataset ds;  ...fill...;  RETURN_IF_ERROR(ds.Save("/work/main/data/tiny"));
//   ASSIGN_OR_RETURN(Dataset loaded, Dataset::Load("/work/main/data/tiny"));
//
// Not a generator and not a sampler of training batches: those live in tools/ and common/model.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/hand/pose_layout.h"
#include "common/scores/scores.h"
#include "common/steering/state_codec.h"

namespace negrasp::dataset {

// Version of the on-disk format; bump on any layout change. Load() rejects other versions.
inline constexpr uint32_t kFormatVersion = 1;

// Default number of sampled surface points per object.
inline constexpr int kDefaultPointsPerObject = 2048;
// Grasp vector: translation (3, m) + axis-angle (3, rad) + 22 joints (rad),
// docs/reference.md, ShadowHand (common/hand/pose_layout.h).
using hand::kNumJoints;
using hand::kPoseDim;
// Contact slots of the model state x_c (docs/design.md, Model: 8 × (xyz, occupancy)).
using steering::kNumContactSlots;
// Hand links in the order of docs/reference.md, ShadowHand, "Links" (the same order as
// common/hand's link indices): 0 palm; 1-3 ff proximal/middle/distal; 4-6 mf; 7-9 rf;
// 10 lfmetacarpal, 11-13 lf proximal/middle/distal; 14-16 th proximal/middle/distal. kNoLink (17)
// marks an empty slot.
using hand::kNoLink;
using hand::kNumLinks;
// Contact threshold τ_v (paper Appendix "Metrics": 4 mm for every contact test).
using scores::kContactThresholdM;
// Contested-part thresholds (Appendix "Datasets", step 1): touched below τ_v (4 mm), avoided
// above 10 mm.
inline constexpr float kTouchThresholdM = kContactThresholdM;
inline constexpr float kAvoidThresholdM = 0.010f;

// Link names in index order (e.g. LinkName(0) == "palm", LinkName(3) == "ffdistal").
const std::array<const char*, kNumLinks>& LinkNames();

enum class Split { kTrain = 0, kTest = 1 };
const char* SplitName(Split split);  // "train" / "test"
absl::StatusOr<Split> ParseSplit(const std::string& name);

// One object instance: its sampled surface points with normals and per-point part labels.
struct ObjectRecord {
  std::string id;                       // unique, e.g. "mug_0007".
  std::string category;                 // ontology category name, e.g. "mug".
  std::vector<std::string> part_names;  // ontology part names, e.g. {"mug_body", "mug_handle"}.
  Split split = Split::kTrain;
  std::vector<std::array<float, 3>> points;   // [P] xyz, metres, object frame.
  std::vector<std::array<float, 3>> normals;  // [P] unit outward normals.
  std::vector<int32_t> labels;                // [P] index into part_names.
};

// One contact slot of the state x_c.
struct ContactSlot {
  std::array<float, 3> xyz = {0.f, 0.f, 0.f};  // m, object frame, a point on the object surface.
  float occupied = 0.f;                        // 1 when the slot holds a contact, else 0.
  int32_t link = kNoLink;                      // 0..16, kNoLink when unoccupied.
};

// One ground-truth grasp of an object and its measured contact record.
//
// Contact slots: up to 8 (link, object point) pairs where a link's hand surface points come
// within kContactThresholdM of the object, one per link (that link's nearest object point),
// ordered by link index; if more than 8 links touch, the 8 closest are kept (still ordered by
// link index); remaining slots are unoccupied (occupied 0, link kNoLink, xyz 0).
struct GraspRecord {
  std::string object_id;
  std::array<float, kPoseDim> pose{};  // translation (m), axis-angle (rad), 22 joints (rad).
  std::array<ContactSlot, kNumContactSlots> contacts{};
  // [num parts of the object] min distance (m) from the hand surface points to each part.
  std::vector<float> part_clearance_m;
  // Parts (indices into the object's part_names) with clearance < kContactThresholdM, ascending.
  std::vector<int32_t> touched_parts;
  // For each of the 17 links, the part index its nearest contact lands on, or -1 when the link
  // is farther than kContactThresholdM from the object.
  std::array<int32_t, kNumLinks> link_contact_part{};
  float penetration_m = 0.f;  // max depth of object samples inside the hand (m).
  int32_t stable = -1;        // physics check: -1 unknown, 0 unstable, 1 stable.
  int32_t target_part = -1;   // part the synthesiser aimed at (-1 none); informational.
};

enum class InstructionKind { kPositive = 0, kNegated = 1 };
const char* InstructionKindName(InstructionKind kind);  // "positive" / "negated"

// One (grasp, instruction) pair. For a negated instruction the grasp is the reference compliant
// grasp: its clearance from forbidden_part is above kAvoidThresholdM.
struct InstructionRecord {
  int32_t grasp_index = -1;  // index into Dataset::grasps.
  std::string object_id;
  std::string text;
  InstructionKind kind = InstructionKind::kPositive;
  std::string forbidden_part;  // ontology part name; "" for positive.
  std::vector<std::string>
      target_parts;          // parts the instruction directs the hand to (may be empty)
  std::string intent;        // "use" / "hold" / "lift" / "hand over" ("" if none).
  std::string tone;          // negated only: one of the 5 tones; "" otherwise.
  std::string clause_order;  // negated only: "negation_first" / "negation_last" /
                             // "negation_only".
  std::string expression;    // negated only: the avoidance expression id.
  bool has_reason = false;
};

struct Manifest {
  uint32_t format_version = kFormatVersion;
  std::string generator_json = "{}";  // JSON object: the generator's configuration.
  uint64_t seed = 0;
  std::map<std::string, int64_t> counts;  // filled by Save(): objects, grasps, positives, ...
  std::string split = "object-level";     // how train/test was drawn.
};

struct Dataset {
  Manifest manifest;
  std::vector<ObjectRecord> objects;
  std::vector<GraspRecord> grasps;
  std::vector<InstructionRecord> positives;
  std::vector<InstructionRecord> neggrasp;

  // Index of the object with `id`, or -1.
  int ObjectIndex(const std::string& id) const;

  // Checks internal consistency (sizes, label/link ranges, references). Save() and Load() call it.
  absl::Status Validate() const;

  // Writes DIR (created if missing; files are replaced). Updates manifest.counts.
  absl::Status Save(const std::string& dir);
  // Reads and validates DIR. Errors name the file and what is wrong (kDataLoss for corrupt or
  // truncated files, kNotFound for missing ones, kFailedPrecondition for a version mismatch).
  static absl::StatusOr<Dataset> Load(const std::string& dir);
};

// The grasps alone, in grasps.bin's framing (magic, version, checksum): the committed grasp records
// from which negrasp-gen-dataset rebuilds a dataset (objects regenerate from the seed). Load
// checks the framing only; Dataset::Validate checks the grasps against their objects.
absl::Status SaveGraspRecords(const std::string& path, const std::vector<GraspRecord>& grasps);
absl::StatusOr<std::vector<GraspRecord>> LoadGraspRecords(const std::string& path);

// Per-object count of points per part, handy for checks.
std::vector<int> PartPointCounts(const ObjectRecord& object);

}  // namespace negrasp::dataset
