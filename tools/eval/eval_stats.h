#pragma once
// The statistics a NegGrasp table needs to be read at all (issue 16): which cells are large
// enough to enter a macro average, how many cells actually contribute variance to a bootstrap
// interval, how hard the evaluated cases are, and the spread over seeds.
//
//   CellPlan plan = PlanCells(cells_of_cases, kMinCellCases);
//   std::vector<scores::ScoredCase> macro_cases = ApplyCellPlan(plan, cases);
//   scores::Aggregate macro = scores::AggregateScores(macro_cases);   // macro from here
//   int k = CellsContributingVariance(macro_bon, macro_full, scores::Metric::kViol);
//
// The cell-size rule. A cell (category, forbidden part) with at least `min_cases` cases enters
// the macro average as it is. The cells of one category that are each below the floor are pooled
// into one cell "<category>/(merged)", which enters the macro average when the pool reaches the
// floor; a pool (or a lone small cell) still below it is dropped from the macro average. Micro
// averages keep every evaluated case. Every cell's fate is in the plan, so a report can list it:
// no cell is kept, merged or dropped silently. Why: one case in a singleton cell moves a macro
// figure by 100/|C| points, and a stratified bootstrap holds a singleton cell fixed.
//
// Not the scores: those are common/scores (Eq. 7-11 of the paper's Metrics appendix).

#include <map>
#include <string>
#include <vector>

#include "common/dataset/dataset.h"
#include "common/scores/scores.h"
#include "tools/eval/eval_cases.h"

namespace negrasp::eval {

// The floor of issue 16: every reported cell holds at least 30 cases.
inline constexpr int kMinCellCases = 30;

struct CellFate {
  enum class Kind { kKept, kMerged, kDropped };
  std::string cell;  // "category/forbidden_part"
  int cases = 0;
  Kind kind = Kind::kKept;
  std::string macro_cell;  // the cell it is averaged in ("" when dropped)
};
const char* CellFateName(CellFate::Kind kind);  // "kept", "merged", "dropped"

struct CellPlan {
  int min_cases = 0;
  std::vector<CellFate> cells;  // every cell of the input, by name
  int macro_cells = 0;          // cells of the macro average after merging
  int dropped_cases = 0;        // cases outside every macro cell
  // The macro cell of `cell`, "" when it is dropped or unknown.
  std::string MacroCell(const std::string& cell) const;
};

// REQUIRES: min_cases >= 0 (0 keeps every cell). `case_cells` holds one cell name per case.
CellPlan PlanCells(const std::vector<std::string>& case_cells, int min_cases);

// The cases that enter the macro average, relabelled with their macro cell (order kept).
std::vector<scores::ScoredCase> ApplyCellPlan(const CellPlan& plan,
                                              const std::vector<scores::ScoredCase>& cases);

// Cells in which the paired bootstrap of macro(b) − macro(a) can vary: at least two cases and,
// for a mean metric, per-case differences b_i − a_i that are not all equal (for Clear, a median:
// values of a or b not all equal). A cell outside this count is held fixed by every draw.
// REQUIRES: a and b score the same cases in the same order.
int CellsContributingVariance(const std::vector<scores::ScoredCase>& a,
                              const std::vector<scores::ScoredCase>& b, scores::Metric m);

// How hard the evaluated cases are (paper Appendix "Datasets", step 1 mining protocol).
struct Difficulty {
  int cases = 0;
  // Median over cases of the reference compliant grasp's clearance from F (paper: 26.4 mm).
  double median_avoid_margin_mm = 0;
  // Per (object, forbidden part) of the evaluated cases: the share of the object's ground-truth
  // grasps that touch the part (clearance below the 4 mm touch threshold); median and mean over
  // those pairs.
  int object_part_pairs = 0;
  double median_touching_share = 0;
  double mean_touching_share = 0;
};
Difficulty ComputeDifficulty(const dataset::Dataset& data, const std::vector<EvalCase>& cases);

// The q-quantile (0..1) of values by the nearest rank; NaN when empty.
double Quantile(std::vector<float> values, double q);

// Mean and sample standard deviation (n − 1); σ is NaN for fewer than two values.
struct MeanSigma {
  double mean = 0;
  double sigma = 0;
  int n = 0;
};
MeanSigma MeanAndSigma(const std::vector<double>& values);

}  // namespace negrasp::eval
