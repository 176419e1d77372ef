#pragma once
// The statistics the paper reports for NegGrasp (Appendix "Datasets", "Statistics" and step 4),
// computed for a dataset: instruction counts per split, scenes, (scene, part) pairs, categories,
// test objects / categories / (category, forbidden part) cells, median avoidance margin, median
// within-group 4-gram similarity, mean characters, share with a reason; plus grasp figures.
//
//   DatasetStats s = ComputeStats(ds);
//   std::cout << FormatStats(s);

#include <map>
#include <string>

#include "common/dataset/dataset.h"

namespace negrasp::gen_dataset {

struct DatasetStats {
  int objects = 0, objects_train = 0, objects_test = 0;
  int grasps = 0;
  double mean_contact_links = 0.0;
  double median_penetration_mm = 0.0;
  int positives = 0;
  int negated = 0, negated_train = 0, negated_test = 0;
  int scenes = 0;            // objects with at least one negated instruction.
  int scene_part_pairs = 0;  // unique (object, forbidden part).
  int categories = 0;        // categories with at least one negated instruction.
  int test_objects = 0, test_categories = 0, test_cells = 0;
  double median_avoid_margin_mm = 0.0;      // reference grasp's clearance from the forbidden part.
  double median_pairwise_similarity = 0.0;  // within (category, part) groups, per split.
  double median_nearest_similarity = 0.0;   // each sentence vs its most similar group mate.
  double max_similarity = 0.0;
  int duplicate_sentences = 0;  // identical texts within a split.
  double mean_characters = 0.0;
  double reason_share = 0.0;
  double target_share = 0.0;          // share naming where to grasp.
  double max_expression_share = 0.0;  // over both splits, the largest per-split share.
  std::map<std::string, int> expressions, tones, clause_orders;
  std::map<std::string, int> test_cell_counts;  // "category/part" -> cases
};

DatasetStats ComputeStats(const dataset::Dataset& ds);
std::string FormatStats(const DatasetStats& stats);

}  // namespace negrasp::gen_dataset
