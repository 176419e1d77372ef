#pragma once
// negrasp-eval's scoring: the predictions of every method on the evaluated set S, scored by the
// paper's Eq. 7-9 (common/scores) with the cell plan of eval_stats.h applied to the macro
// averages. What the report shows of them is eval_report.h.
//
//   ScoredRun run = ScoreRun(data, cases, predictions, methods, seeds, min_cell_cases);
//   run.scores.at("full").aggregate.macro[...]

#include <map>
#include <string>
#include <vector>

#include "common/dataset/dataset.h"
#include "common/geometry/point_kdtree.h"
#include "common/scores/scores.h"
#include "tools/eval/eval_cases.h"
#include "tools/eval/eval_stats.h"

namespace negrasp::eval {

// Predictions per method, then per run seed, then per case id.
using PredictionTable = std::map<std::string, std::map<int, std::map<int, Prediction>>>;

struct MethodScores {
  std::vector<scores::ScoredCase> cases;        // over the shared case set, in case order
  std::vector<scores::ScoredCase> macro_cases;  // the cell plan applied: what macro averages
  scores::Aggregate aggregate;  // micro over `cases`; macro and cells over `macro_cases`
  // Diversity (DexGYS): per object, std of translation, rotation and joints, averaged over
  // objects with at least two grasps.
  double diversity_translation_cm = 0, diversity_rotation_deg = 0, diversity_joints_deg = 0;
  double mean_sample_s = 0;
  // Physics (FCL against the mesh) of the returned grasps that were validated, metres.
  std::vector<float> physics_penetration_m;
  double mean_refine_s = 0, mean_physics_tries = 0;
};

// One method's predictions `preds` (by case id) on the shared cases `shared`, with micro
// averages over all of them. `trees` caches each object's point tree across calls.
// REQUIRES: every id of `shared` is in `by_id` and `preds`.
MethodScores ScoreMethod(const dataset::Dataset& data, const std::map<int, const EvalCase*>& by_id,
                         const std::vector<int>& shared, const std::map<int, Prediction>& preds,
                         const CellPlan& plan, std::map<int, geometry::PointKdTree>* trees);

struct ScoredRun {
  int cases_total = 0;
  // The evaluated set S: grounded and answered in every method and seed (shared, as in the
  // paper); the other cases are counted as failed (some call failed) or as having no region.
  std::vector<int> shared;
  int no_region = 0, failed = 0;
  CellPlan plan;
  Difficulty difficulty;
  std::vector<std::string> methods;                          // scored, in the order asked
  std::vector<int> seeds;                                    // asked; the first makes the tables
  std::map<std::string, MethodScores> scores;                // under the first seed
  std::map<std::string, std::vector<MethodScores>> by_seed;  // methods with several seeds
};

// Scores `methods` of `preds` on `cases` under the cell-size floor `min_cell_cases`.
// REQUIRES: every method has predictions under seeds.front().
ScoredRun ScoreRun(const dataset::Dataset& data, const std::vector<EvalCase>& cases,
                   const PredictionTable& preds, const std::vector<std::string>& methods,
                   const std::vector<int>& seeds, int min_cell_cases);

}  // namespace negrasp::eval
