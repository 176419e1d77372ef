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
// Deterministic for a config (including its seed). Single threaded.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/dataset/dataset.h"
#include "tools/gen_dataset/grasp_synth.h"
#include "tools/gen_dataset/neggrasp_builder.h"

namespace negrasp::gen_dataset {

struct GenerateConfig {
  std::string size = "custom";
  std::vector<std::string> categories;  // empty = every ontology category.
  int train_objects = 1;                // per category.
  int test_objects = 1;                 // per category.
  uint64_t seed = 0;
  SynthConfig synth;                    // grasps_per_object, filters, physics hook.
  // Called after each category with a one-line summary (empty = silent).
  std::function<void(const std::string&)> progress;
};

// "tiny": 6 categories × (1 + 1) objects × 6 grasps; "small": 21 × (8 + 3) × 24;
// "full": 21 × (24 + 7) × 32. InvalidArgument otherwise.
absl::StatusOr<GenerateConfig> SizePreset(const std::string& size);

// The first `train` train and first `test` test instance indices of `category`.
std::vector<int> PickInstances(const std::string& category, int train, int test);

struct GenerateReport {
  FilterCounts filters;
  BuildReport build;
  double seconds = 0.0;
};

absl::StatusOr<dataset::Dataset> GenerateDataset(const GenerateConfig& config,
                                                 GenerateReport* report = nullptr);

// "placed 93.1 %; penetration <= 5 mm 71.0 %; ..." shares of the candidates.
std::string FormatFilterShares(const FilterCounts& counts);

}  // namespace negrasp::gen_dataset
