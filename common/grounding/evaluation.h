#pragma once
// Grounding quality on labelled objects, through the Grounder interface (so it measures exactly
// what a backend answers): per-part IoU, per-object mIoU, per-category tables, and the
// forbidden-region IoU of NegGrasp cases (paper Appendix "Datasets"; F is "the set of points that
// receive a flagged name", Sec. 3.2).
//
//   std::vector<LabelledCloud> test = TestClouds(dataset);
//   ASSIGN_OR_RETURN(auto table, EvaluateCategories(grounder, test, dataset.neggrasp,
//   NameStyle::kParser)); std::cout << FormatTable(table);
//
// Not a trainer (training.h). Thread-compatible.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/dataset/dataset.h"
#include "common/grounding/grounder.h"

namespace negrasp::grounding {

// One object's cloud with its ground-truth labels (index into part_names, ontology order).
struct LabelledCloud {
  std::string id;
  std::string category;
  std::vector<std::string> part_names;
  std::vector<Eigen::Vector3f> points;
  std::vector<int32_t> labels;
};

LabelledCloud CloudFromRecord(const dataset::ObjectRecord& record);
// The dataset's objects of one split.
std::vector<LabelledCloud> CloudsOfSplit(const dataset::Dataset& data, dataset::Split split);

// IoU of the point sets {pred == p} and {truth == t}; 1 when both are empty.
double SetIoU(const std::vector<int32_t>& pred, int32_t p, const std::vector<int32_t>& truth,
              int32_t t);

// How the vocabulary of an evaluation call names each part.
enum class NameStyle {
  kParser,   // the ontology's "{noun}_{part}", as the parser emits them.
  kHeldOut,  // HeldOutName(): a variant never seen in training.
};

// One part's IoU, averaged over the objects of a category.
struct PartScore {
  std::string part;  // ontology part name
  int objects = 0;
  double iou = 0;
  // Objects whose cloud holds no point of the part (a partial view): their IoU is 1 when no point
  // is predicted as the part, else 0.
  int absent = 0;
};

struct CategoryScore {
  std::string category;
  int objects = 0;
  double miou = 0;               // mean over objects of the mean part IoU
  int neggrasp_cases = 0;        // NegGrasp cases on these objects
  double forbidden_iou = 0;      // mean IoU of F against the forbidden part, over cases
  int empty_regions = 0;         // cases whose F came back empty
  std::vector<PartScore> parts;  // in part_names order; empty on the "all" row
};

// Grounds every cloud once with its category's full vocabulary in `style` and scores it; for
// every NegGrasp case on those clouds (cases on other objects are ignored), scores F for the
// case's forbidden part. Rows in ontology order, then an "all" row (objects: mean over all
// objects; cases: mean over all cases).
absl::StatusOr<std::vector<CategoryScore>> EvaluateCategories(
    const Grounder& grounder, const std::vector<LabelledCloud>& clouds,
    const std::vector<dataset::InstructionRecord>& neggrasp, NameStyle style);

// A Markdown table of the rows.
std::string FormatTable(const std::vector<CategoryScore>& rows);

}  // namespace negrasp::grounding
