#pragma once
// The grounding head on scan-like test clouds (issue 22, item 2, the robustness baseline): the
// dataset's held-out test objects regenerated from their generator (objects::MakeInstance with
// the manifest's seed) and resampled by objects::ScanLikeCloud under each condition, scored with
// grounding::EvaluateCategories.
//
//   ASSIGN_OR_RETURN(std::string md, ScanRobustnessReport(grounder, data, options));
//
// Not a trainer; thread-compatible.

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/dataset/dataset.h"
#include "common/grounding/evaluation.h"
#include "common/grounding/grounder.h"
#include "common/objects/scan_augment.h"

namespace negrasp::grounding_tools {

// `scan`'s points and labels as a LabelledCloud of `instance`'s category and parts, named `id`.
grounding::LabelledCloud ToLabelledCloud(std::string id, const objects::ObjectInstance& instance,
                                         objects::ScanCloud scan);

// The objects of `data` in `split`, each regenerated and resampled `repeats` times under
// `augmentations` (seeds from `seed`, the repeat and the object id; ids get a "#r" suffix when
// repeats > 1), with the draws' `bounds`. InvalidArgument for an id that is not
// <category>_<4 digits>, FailedPrecondition when the regenerated object's part names differ from
// the record's.
absl::StatusOr<std::vector<grounding::LabelledCloud>> ScanClouds(
    const dataset::Dataset& data, dataset::Split split,
    const std::vector<objects::ScanAugmentation>& augmentations, int num_points, int repeats,
    uint64_t seed, const objects::ScanAugmentBounds& bounds = {});

// Training clouds for the head (tools/train_grounding --augment): the stored training clouds,
// then `copies` scan-like clouds per training object for each condition of `conditions` (';'-
// separated, each a comma list of ParseAugmentations names). "" gives the stored clouds only.
// Seeds differ from ScanClouds' test draws for the same `seed` (a salt), so a head trained with
// them is not evaluated on its own draws. `bounds` widens or narrows the draws (e.g. stretch
// beyond the default 0.7-1.4). Ids: the record's, then "#copy" and "@condition" for the copies.
absl::StatusOr<std::vector<grounding::LabelledCloud>> AugmentedTrainingClouds(
    const dataset::Dataset& data, const std::string& conditions, int copies, int num_points,
    uint64_t seed, const objects::ScanAugmentBounds& bounds = {});

// The object id of a training cloud of AugmentedTrainingClouds ("mug_0007#1@noise" ->
// "mug_0007").
std::string BaseObjectId(const std::string& cloud_id);

struct ScanEvalOptions {
  // Each a comma-separated ParseAugmentations list ("clean": resampled without augmentation).
  std::vector<std::string> conditions;
  int num_points = dataset::kDefaultPointsPerObject;
  int repeats = 3;
  uint64_t seed = 0;
};

struct ConditionScore {
  std::string condition;  // AugmentationLabel, or "dataset" for the stored clouds
  std::vector<grounding::CategoryScore> rows;  // EvaluateCategories' rows, "all" last
};

// The dataset's stored test clouds first ("dataset"), then every condition, with parser names.
absl::StatusOr<std::vector<ConditionScore>> EvaluateScanConditions(
    const grounding::Grounder& grounder, const dataset::Dataset& data,
    const ScanEvalOptions& options);

// Markdown: a summary (one row per condition: objects, mIoU, its drop from "dataset", parts below
// 0.5, forbidden-region IoU, empty F), per-category mIoU and per-part IoU (one column each).
std::string FormatScanReport(const std::vector<ConditionScore>& scores);

}  // namespace negrasp::grounding_tools
