#pragma once
// One call that builds a whole synthetic dataset: procedural objects of each category
// (object-level split of common/objects), ShadowHand grasps per object (grasp_synth.h), DexGYS
// positives and NegGrasp instructions (neggrasp_builder.h), with the manifest filled in.
//
//   GenerateConfig config = SizePreset("tiny").value();
//   config.seed = 3;
//   GenerateReport report;
//   ASSIGN_OR_RETURN(dataset::Dataset ds, GenerateDataset(config, &report));
//
// Deterministic for a config (including its seed), whatever the thread count.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/dataset/dataset.h"
#include "nlohmann/json.hpp"
#include "tools/gen_dataset/grasp_synth.h"
#include "tools/gen_dataset/neggrasp_builder.h"

namespace negrasp::gen_dataset {

struct GenerateConfig {
  std::string size = "custom";
  std::vector<std::string> categories;  // empty = every ontology category.
  int train_objects = 1;                // per category.
  int test_objects = 1;                 // per category.
  uint64_t seed = 0;
  SynthConfig synth;  // grasps_per_object, filters, physics hook.
  // Objects synthesised at once. Each object's grasps depend only on its seed, so the dataset is
  // the same for every thread count. With threads > 1 and a physics filter, worker_physics holds
  // one filter per worker (the filters are single-threaded) and synth.physics is ignored.
  int threads = 1;
  std::vector<PhysicsFilter> worker_physics;
  // When set, no synthesis: each object takes the records whose object_id names it, in order
  // (the committed grasp records, dataset::LoadGraspRecords). Every record must name an object.
  const std::vector<dataset::GraspRecord>* grasp_records = nullptr;
  // Called with one-line summaries: a progress bar with an ETA after each object, then one line
  // per category (empty = silent).
  std::function<void(const std::string&)> progress;
};

// "tiny": 6 categories × (1 + 1) objects × 6 grasps; "small": 21 × (8 + 3) × 24;
// "full": 21 × (24 + 7) × 32. InvalidArgument otherwise.
absl::StatusOr<GenerateConfig> SizePreset(const std::string& size);

// The first `train` train and first `test` test instance indices of `category`.
std::vector<int> PickInstances(const std::string& category, int train, int test);

// What the kept grasps of one category look like.
struct CategoryReport {
  std::string category;
  FilterCounts filters;
  // Penetration (point estimate, GraspRecord::penetration_m) percentiles of the kept grasps (mm).
  double penetration_p50_mm = 0.0, penetration_p90_mm = 0.0, penetration_max_mm = 0.0;
  double mean_contact_links = 0.0;  // links within 4 mm, per kept grasp
  int min_grasps_per_object = 0;    // over the category's objects
};

struct GenerateReport {
  FilterCounts filters;
  std::vector<CategoryReport> categories;
  BuildReport build;
  double seconds = 0.0;
};

absl::StatusOr<dataset::Dataset> GenerateDataset(const GenerateConfig& config,
                                                 GenerateReport* report = nullptr);

// The "neggrasp" statistics of the manifest's generator entry.
nlohmann::json NegGraspJson(const BuildReport& build);

// Committed grasp records: DIR/grasps.bin (dataset::SaveGraspRecords) and DIR/records.json (the
// seed, the split rule and the manifest's generator entry). RebuildFromRecords regenerates the
// objects from the seed, takes the grasps from the records and mines NegGrasp again, and returns
// the dataset the synthesis run saved, byte for byte once saved; FailedPrecondition when the
// rebuilt NegGrasp statistics differ from the stored ones.
absl::Status SaveRecords(const dataset::Dataset& ds, const std::string& dir);
absl::StatusOr<dataset::Dataset> RebuildFromRecords(const std::string& dir, int threads = 1);
// The dataset of `grasps` under a records.json document `records` (seed, split, generator entry):
// objects regenerated, NegGrasp mined into *report. RebuildFromRecords is this plus reading the
// files and checking the NegGrasp statistics against the stored ones.
absl::StatusOr<dataset::Dataset> BuildFromGraspRecords(
    const nlohmann::json& records, const std::vector<dataset::GraspRecord>& grasps, int threads,
    GenerateReport* report);

// "placed 93.1 %; energy 40.2 %; penetration <= 5 mm 71.0 %; ..." shares of the candidates.
std::string FormatFilterShares(const FilterCounts& counts);

}  // namespace negrasp::gen_dataset
