#pragma once
// The grounding head on held-out shape families (issue 22, items 2 and 3): objects of
// objects::ShapeFamilies(), whose settings lie outside every training range, scored beside the
// in-distribution test objects, from full clouds and from single-view partial ones
// (objects::ScanLikeCloud's view sampling), with the reliability curve of the per-point
// confidence.
//
//   ASSIGN_OR_RETURN(FamilyEval eval, EvaluateFamilies(grounder, data, FamilyEvalOptions{}));
//   std::cout << FormatFamilyReport(eval);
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
#include "tools/train_grounding/scan_eval.h"

namespace negrasp::grounding_tools {

// `instances` objects of every held-out family (objects::MakeFamilyInstance with
// `dataset_seed`, indices first_instance..first_instance + instances - 1), each drawn as one
// cloud of `num_points` under `augmentations` (seeds from `seed` and the object id). Categories
// are the families' categories.
absl::StatusOr<std::vector<grounding::LabelledCloud>> FamilyClouds(
    const std::vector<objects::ScanAugmentation>& augmentations, int instances, int num_points,
    uint64_t dataset_seed, uint64_t seed, int first_instance = 0);

// Confidence bins [lo, hi) (the last one closed at 1) against the share of points whose
// predicted label is right.
struct ReliabilityBin {
  double lo = 0, hi = 0;
  int64_t points = 0;
  double mean_confidence = 0;  // 0 for an empty bin
  double accuracy = 0;         // 0 for an empty bin
};

struct Reliability {
  std::string condition;
  std::vector<ReliabilityBin> bins;
  int64_t points = 0;
  double accuracy = 0, mean_confidence = 0;
  // Expected calibration error: sum over bins of points/total * |accuracy - mean confidence|;
  // maximum calibration error: the largest gap over non-empty bins.
  double ece = 0, mce = 0;
};

// Grounds every cloud with its parts' parser names and bins the per-point confidence in
// `num_bins` equal bins (>= 1, else InvalidArgument).
absl::StatusOr<Reliability> MeasureReliability(const grounding::Grounder& grounder,
                                               const std::vector<grounding::LabelledCloud>& clouds,
                                               int num_bins, const std::string& condition);

struct FamilyEvalOptions {
  int instances = 5;     // per family
  int test_repeats = 3;  // resampled clouds per in-distribution test object and condition
  int num_points = dataset::kDefaultPointsPerObject;
  int bins = 10;
  uint64_t seed = 0;
};

struct FamilyEval {
  // "test (stored)", "test clean", "test single_view", "families clean", "families single_view".
  std::vector<ConditionScore> scores;
  // "test clean", "families clean", "families single_view".
  std::vector<Reliability> reliability;
};

absl::StatusOr<FamilyEval> EvaluateFamilies(const grounding::Grounder& grounder,
                                            const dataset::Dataset& data,
                                            const FamilyEvalOptions& options);

// Markdown: the families and their held-out settings against the training ranges, the drops, the
// issue's target (held-out-family mIoU >= 0.80, no part below 0.5) met or not, FormatScanReport's
// tables, and one reliability table per condition.
std::string FormatFamilyReport(const FamilyEval& eval);

// The validation set for choosing training settings, disjoint from every reported figure:
// `held_out` (training objects left out of training, their stored clouds: "validation objects")
// and the families' objects from `first_instance` (the reported ones are 0..instances-1), clean
// and single-view ("validation families clean", "validation families single_view"), with
// parser names. InvalidArgument when first_instance < options.instances (the reported ones).
absl::StatusOr<std::vector<ConditionScore>> EvaluateValidation(
    const grounding::Grounder& grounder, const std::vector<grounding::LabelledCloud>& held_out,
    const FamilyEvalOptions& options, int first_instance, uint64_t dataset_seed);

// condition,lo,hi,points,mean_confidence,accuracy: one line per bin, for the plot script.
std::string ReliabilityCsv(const FamilyEval& eval);

}  // namespace negrasp::grounding_tools
