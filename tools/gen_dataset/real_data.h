#pragma once
// Converters from the real datasets behind NegGrasp into the project's dataset format
// (docs/reference.md, Real data formats), so real objects and grasps go through the same
// NegGrasp builder, trainer and evaluator as the synthetic ones:
//   * OakInk part-labelled objects: OakBase/<category>/<obj_name>/part_XX.ply (points) with
//     part_XX.json {"name", "attr": [...]}; category spellings differ between OakBase and Shape
//     (frying_pan / fryingpan, scissor / scissors, ...), mapped by one table here;
//   * DexGYSNet grasp records {cate_id, obj_id, action_id (1 use, 2 hold, 3 lift, 4 hand over),
//     dex_grasp (28 floats), guidance}: each becomes a GraspRecord (contact record measured on
//     the object's points by ContactRecorder) and a positive InstructionRecord (the guidance).
//
//   ASSIGN_OR_RETURN(dataset::ObjectRecord mug, LoadOakInkPartObject(dir, "mug", options));
//   ASSIGN_OR_RETURN(auto records, ParseDexGysJson(text, "train_with_guide_v2.1.json"));
//   RETURN_IF_ERROR(AddDexGysRecords(records, &ds, &report));
//
// Not a downloader: the files must already be on disk.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/dataset/dataset.h"

namespace negrasp::gen_dataset {

// Ontology category for an OakInk category name in either spelling ("fryingpan", "frying_pan",
// "scissor", "wineglass", "trigger_sprayer", "cylinder_bottle", ...); "" when the ontology has
// no such category.
std::string OntologyCategoryForOakInk(std::string_view oak_category);

// Ontology part name for an OakInk part name within an ontology category: matched against the
// parts' display names and synonyms (case-, space- and underscore-insensitive); otherwise
// "{noun}_{name}" in snake case.
std::string OntologyPartName(std::string_view category, std::string_view oak_part_name);

struct OakInkObjectOptions {
  std::string id;  // object id to store; default: the directory's base name.
  dataset::Split split = dataset::Split::kTrain;
  int num_points = dataset::kDefaultPointsPerObject;
  uint64_t seed = 0;  // subsampling.
};

// Reads every part_XX.ply / part_XX.json pair of one OakBase object directory. Points are
// shifted so the bounding-box centre of all parts is the origin (the DexGYSNet convention),
// subsampled (or resampled with repetition) to num_points, normals taken from the PLY or
// estimated from 12 neighbours and oriented away from the centre. Parts mapping to the same
// ontology name are merged. NotFound without parts, InvalidArgument for a bad file (named).
absl::StatusOr<dataset::ObjectRecord> LoadOakInkPartObject(const std::string& object_dir,
                                                           std::string_view oak_category,
                                                           const OakInkObjectOptions& options);

struct DexGysRecord {
  int cate_id = 0;
  std::string obj_id;
  int action_id = 0;  // 1 use, 2 hold, 3 lift, 4 hand over.
  std::array<float, dataset::kPoseDim> dex_grasp{};
  std::string guidance;
};

// Parses a DexGYSNet JSON list. InvalidArgument naming the record index on a bad record.
absl::StatusOr<std::vector<DexGysRecord>> ParseDexGysJson(const std::string& text,
                                                          const std::string& name);

// "use", "hold", "lift", "hand over"; "" for an unknown id.
std::string IntentForActionId(int action_id);

struct DexGysConversion {
  int grasps = 0;
  int skipped_unknown_object = 0;
};

// Appends one grasp (measured against the object whose id equals obj_id) and one positive
// instruction per record. Records whose object is not in `ds` are skipped and counted.
absl::Status AddDexGysRecords(const std::vector<DexGysRecord>& records, dataset::Dataset* ds,
                              DexGysConversion* report = nullptr);

// Loads every OakBase/<category>/<obj_name>/ directory that holds part files (categories the
// ontology lacks are skipped and counted), adds the DexGYSNet records of `dexgys_json_paths`
// (objects matched by obj_id == obj_name), marks the objects named in `test_ids` as test, and
// builds positives (DexGYSNet guidance) and NegGrasp on top (BuildInstructions; the DexGYS
// guidance replaces the template positives).
struct RealDataReport {
  int objects = 0;
  int skipped_categories = 0;
  DexGysConversion dexgys;
};
absl::StatusOr<dataset::Dataset> ConvertRealData(const std::string& oakbase_dir,
                                                 const std::vector<std::string>& dexgys_json_paths,
                                                 const std::vector<std::string>& test_ids,
                                                 uint64_t seed, RealDataReport* report = nullptr);

}  // namespace negrasp::gen_dataset
