#include "tools/eval/eval_scoring.h"

#include <array>
#include <cmath>

#include "common/hand/hand_object.h"
#include "common/hand/pose_layout.h"
#include "common/hand/shadow_hand.h"

namespace negrasp::eval {
namespace {

using Pose = std::array<double, hand::kPoseDim>;

// The diversity fields of `ms` from the returned poses of each object.
void AddDiversity(const std::map<int, std::vector<Pose>>& poses_by_object, MethodScores* ms) {
  int objects_counted = 0;
  for (const auto& [o, poses] : poses_by_object) {
    if (poses.size() < 2) continue;
    auto stdev = [&poses](int lo, int hi) {
      double total = 0;
      for (int k = lo; k < hi; ++k) {
        double mean = 0, sq = 0;
        for (const auto& q : poses) mean += q[k];
        mean /= poses.size();
        for (const auto& q : poses) sq += (q[k] - mean) * (q[k] - mean);
        total += std::sqrt(sq / poses.size());
      }
      return total / (hi - lo);
    };
    ms->diversity_translation_cm += 100 * stdev(hand::kTranslationOffset, hand::kRotationOffset);
    ms->diversity_rotation_deg += 180 / M_PI * stdev(hand::kRotationOffset, hand::kJointOffset);
    ms->diversity_joints_deg += 180 / M_PI * stdev(hand::kJointOffset, hand::kPoseDim);
    ++objects_counted;
  }
  if (objects_counted > 0) {
    ms->diversity_translation_cm /= objects_counted;
    ms->diversity_rotation_deg /= objects_counted;
    ms->diversity_joints_deg /= objects_counted;
  }
}

// Eq. 7-9 of one returned grasp, with its penetration depth and the particle-level columns.
scores::CaseScore ScoreGrasp(const dataset::ObjectRecord& object, const EvalCase& c,
                             const Prediction& p, const Pose& pose,
                             std::map<int, geometry::PointKdTree>* trees) {
  const auto surface = hand::ShadowHandModel::Default().SurfacePointsEigen(pose.data());
  std::vector<Eigen::Vector3f> hand_points;
  hand_points.reserve(surface.size());
  for (const auto& q : surface) hand_points.push_back(q.cast<float>());
  std::vector<Eigen::Vector3f> object_points;
  for (const auto& q : object.points) object_points.emplace_back(q[0], q[1], q[2]);
  std::vector<int> labels(object.labels.begin(), object.labels.end());
  scores::CaseScore score = scores::ScoreCase(hand_points, object_points, labels, c.forbidden_label,
                                              c.target_labels, p.stable);
  auto it = trees->find(c.object);
  if (it == trees->end()) it = trees->emplace(c.object, geometry::PointKdTree(object_points)).first;
  score.penetration_m =
      static_cast<float>(hand::MaxObjectPointDepthInHand(it->second, pose.data()));
  if (p.particle_viol >= 0) score.particle_viol = p.particle_viol;
  if (p.particle_spread_m >= 0) score.particle_spread_m = p.particle_spread_m;
  return score;
}

}  // namespace

MethodScores ScoreMethod(const dataset::Dataset& data, const std::map<int, const EvalCase*>& by_id,
                         const std::vector<int>& shared, const std::map<int, Prediction>& preds,
                         const CellPlan& plan, std::map<int, geometry::PointKdTree>* trees) {
  MethodScores ms;
  std::map<int, std::vector<Pose>> poses_by_object;
  double sample_sum = 0;
  for (int id : shared) {
    const EvalCase& c = *by_id.at(id);
    const Prediction& p = preds.at(id);
    Pose pose{};
    for (int k = 0; k < hand::kPoseDim; ++k) pose[k] = p.pose[k];
    poses_by_object[c.object].push_back(pose);
    ms.cases.push_back({c.cell(), ScoreGrasp(data.objects[c.object], c, p, pose, trees)});
    sample_sum += p.sample_s;
    if (p.physics_penetration_m >= 0) ms.physics_penetration_m.push_back(p.physics_penetration_m);
    ms.mean_refine_s += p.refine_s;
    ms.mean_physics_tries += p.physics_tries;
  }
  if (!shared.empty()) {
    ms.mean_refine_s /= shared.size();
    ms.mean_physics_tries /= shared.size();
    ms.mean_sample_s = sample_sum / shared.size();
  }
  ms.macro_cases = ApplyCellPlan(plan, ms.cases);
  ms.aggregate = scores::AggregateScores(ms.cases);
  const scores::Aggregate macro = scores::AggregateScores(ms.macro_cases);
  ms.aggregate.macro = macro.macro;
  ms.aggregate.cells = macro.cells;
  AddDiversity(poses_by_object, &ms);
  return ms;
}

ScoredRun ScoreRun(const dataset::Dataset& data, const std::vector<EvalCase>& cases,
                   const PredictionTable& preds, const std::vector<std::string>& methods,
                   const std::vector<int>& seeds, int min_cell_cases) {
  ScoredRun run;
  run.cases_total = cases.size();
  run.methods = methods;
  run.seeds = seeds;
  std::map<int, const EvalCase*> by_id;
  for (const auto& c : cases) by_id[c.id] = &c;
  for (const auto& c : cases) {
    bool ok = true, grounded = true;
    for (const auto& [m, per_seed] : preds) {
      for (const auto& [seed, rows] : per_seed) {
        auto it = rows.find(c.id);
        if (it == rows.end() || it->second.code != 0) {
          ok = false;
        } else if (it->second.no_region) {
          grounded = false;
        }
      }
    }
    if (!ok) {
      ++run.failed;
    } else if (!grounded) {
      ++run.no_region;
    } else {
      run.shared.push_back(c.id);
    }
  }
  std::vector<std::string> shared_cells;
  std::vector<EvalCase> shared_cases;
  for (int id : run.shared) {
    shared_cells.push_back(by_id[id]->cell());
    shared_cases.push_back(*by_id[id]);
  }
  run.plan = PlanCells(shared_cells, min_cell_cases);
  run.difficulty = ComputeDifficulty(data, shared_cases);
  std::map<int, geometry::PointKdTree> trees;
  for (const auto& m : methods) {
    const auto& per_seed = preds.at(m);
    run.scores[m] =
        ScoreMethod(data, by_id, run.shared, per_seed.at(seeds.front()), run.plan, &trees);
    if (per_seed.size() < 2) continue;
    for (const auto& [seed, rows] : per_seed) {
      run.by_seed[m].push_back(seed == seeds.front()
                                   ? run.scores[m]
                                   : ScoreMethod(data, by_id, run.shared, rows, run.plan, &trees));
    }
  }
  return run;
}

}  // namespace negrasp::eval
