#include "tools/eval/eval_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace negrasp::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Case indices per cell, in first-seen order of the cases.
std::map<std::string, std::vector<int>> IndicesByCell(
    const std::vector<scores::ScoredCase>& cases) {
  std::map<std::string, std::vector<int>> cells;
  for (int i = 0; i < static_cast<int>(cases.size()); ++i) cells[cases[i].cell].push_back(i);
  return cells;
}

std::string CategoryOf(const std::string& cell) { return cell.substr(0, cell.find('/')); }

}  // namespace

const char* CellFateName(CellFate::Kind kind) {
  switch (kind) {
    case CellFate::Kind::kKept:
      return "kept";
    case CellFate::Kind::kMerged:
      return "merged";
    case CellFate::Kind::kDropped:
      return "dropped";
  }
  return "?";
}

std::string CellPlan::MacroCell(const std::string& cell) const {
  for (const CellFate& f : cells) {
    if (f.cell == cell) return f.macro_cell;
  }
  return "";
}

CellPlan PlanCells(const std::vector<std::string>& case_cells, int min_cases) {
  CellPlan plan;
  plan.min_cases = min_cases;
  std::map<std::string, int> count;
  for (const std::string& c : case_cells) ++count[c];
  // Small cells pooled per category.
  std::map<std::string, int> pool;
  for (const auto& [cell, n] : count) {
    if (n < min_cases) pool[CategoryOf(cell)] += n;
  }
  std::set<std::string> macro;
  for (const auto& [cell, n] : count) {
    CellFate f;
    f.cell = cell;
    f.cases = n;
    if (n >= min_cases) {
      f.macro_cell = cell;
    } else if (pool[CategoryOf(cell)] >= min_cases) {
      f.kind = CellFate::Kind::kMerged;
      f.macro_cell = CategoryOf(cell) + "/(merged)";
    } else {
      f.kind = CellFate::Kind::kDropped;
      plan.dropped_cases += n;
    }
    if (!f.macro_cell.empty()) macro.insert(f.macro_cell);
    plan.cells.push_back(std::move(f));
  }
  plan.macro_cells = static_cast<int>(macro.size());
  return plan;
}

std::vector<scores::ScoredCase> ApplyCellPlan(const CellPlan& plan,
                                              const std::vector<scores::ScoredCase>& cases) {
  std::map<std::string, std::string> macro_of;
  for (const CellFate& f : plan.cells) macro_of[f.cell] = f.macro_cell;
  std::vector<scores::ScoredCase> out;
  out.reserve(cases.size());
  for (const scores::ScoredCase& c : cases) {
    const auto it = macro_of.find(c.cell);
    if (it == macro_of.end() || it->second.empty()) continue;
    out.push_back({it->second, c.score});
  }
  return out;
}

int CellsContributingVariance(const std::vector<scores::ScoredCase>& a,
                              const std::vector<scores::ScoredCase>& b, scores::Metric m) {
  int contributing = 0;
  for (const auto& [cell, idx] : IndicesByCell(a)) {
    if (idx.size() < 2) continue;
    bool varies = false;
    for (size_t j = 1; j < idx.size() && !varies; ++j) {
      const double a0 = scores::Value(a[idx[0]].score, m), aj = scores::Value(a[idx[j]].score, m);
      const double b0 = scores::Value(b[idx[0]].score, m), bj = scores::Value(b[idx[j]].score, m);
      varies = m == scores::Metric::kClear ? (aj != a0 || bj != b0) : (bj - aj != b0 - a0);
    }
    contributing += varies;
  }
  return contributing;
}

Difficulty ComputeDifficulty(const dataset::Dataset& data, const std::vector<EvalCase>& cases) {
  Difficulty d;
  d.cases = static_cast<int>(cases.size());
  std::map<std::string, std::vector<int>> grasps_of_object;
  for (int g = 0; g < static_cast<int>(data.grasps.size()); ++g) {
    grasps_of_object[data.grasps[g].object_id].push_back(g);
  }
  std::vector<float> margins_mm;
  std::map<std::pair<int, int>, double> touching;  // (object, forbidden label) -> share
  for (const EvalCase& c : cases) {
    const dataset::GraspRecord& reference = data.grasps[data.neggrasp[c.id].grasp_index];
    margins_mm.push_back(1000.f * reference.part_clearance_m[c.forbidden_label]);
    const auto key = std::make_pair(c.object, c.forbidden_label);
    if (touching.count(key)) continue;
    const std::vector<int>& grasps = grasps_of_object[data.objects[c.object].id];
    int touch = 0;
    for (int g : grasps)
      touch += data.grasps[g].part_clearance_m[c.forbidden_label] < dataset::kTouchThresholdM;
    touching[key] = grasps.empty() ? kNaN : static_cast<double>(touch) / grasps.size();
  }
  d.median_avoid_margin_mm = Quantile(margins_mm, 0.5);
  std::vector<float> shares;
  double sum = 0;
  for (const auto& [key, share] : touching) {
    if (std::isnan(share)) continue;
    shares.push_back(static_cast<float>(share));
    sum += share;
  }
  d.object_part_pairs = static_cast<int>(shares.size());
  d.median_touching_share = Quantile(shares, 0.5);
  d.mean_touching_share = shares.empty() ? kNaN : sum / shares.size();
  return d;
}

double Quantile(std::vector<float> values, double q) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * values.size()));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

MeanSigma MeanAndSigma(const std::vector<double>& values) {
  MeanSigma out;
  out.n = static_cast<int>(values.size());
  if (values.empty()) return {kNaN, kNaN, 0};
  for (double v : values) out.mean += v;
  out.mean /= out.n;
  if (out.n < 2) {
    out.sigma = kNaN;
    return out;
  }
  double sq = 0;
  for (double v : values) sq += (v - out.mean) * (v - out.mean);
  out.sigma = std::sqrt(sq / (out.n - 1));
  return out;
}

}  // namespace negrasp::eval
