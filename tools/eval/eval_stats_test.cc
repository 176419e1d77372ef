// The cell-size rule, the variance count and the stratified bootstrap on a case whose variance
// is known in closed form, the difficulty statistics and the seed spread.
#include "tools/eval/eval_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace negrasp::eval {
namespace {

using scores::Metric;
using scores::ScoredCase;

// `n` cases of `cell`, the first `violating` of them violating.
void AddCell(const std::string& cell, int n, int violating, std::vector<ScoredCase>* out) {
  for (int i = 0; i < n; ++i) {
    ScoredCase c;
    c.cell = cell;
    c.score.viol = i < violating;
    out->push_back(c);
  }
}

std::vector<std::string> CellsOf(const std::vector<ScoredCase>& cases) {
  std::vector<std::string> cells;
  for (const ScoredCase& c : cases) cells.push_back(c.cell);
  return cells;
}

TEST(CellPlanTest, SmallCellsAreMergedPerCategoryOrDroppedAndEveryFateIsListed) {
  std::vector<ScoredCase> cases;
  AddCell("mug/mug_handle", 40, 0, &cases);
  AddCell("bottle/bottle_cap", 20, 0, &cases);
  AddCell("bottle/bottle_body", 12, 0, &cases);  // 20 + 12 = 32 >= 30: merged
  AddCell("pen/pen_body", 1, 1, &cases);         // 1 + 5 = 6 < 30: both dropped
  AddCell("pen/pen_cap", 5, 0, &cases);
  AddCell("kettle/kettle_lid", 29, 0, &cases);  // alone and one short: dropped
  const CellPlan plan = PlanCells(CellsOf(cases), kMinCellCases);
  ASSERT_EQ(plan.cells.size(), 6u);
  auto fate = [&plan](const std::string& cell) {
    for (const CellFate& f : plan.cells) {
      if (f.cell == cell) return f;
    }
    ADD_FAILURE() << "no fate for " << cell;
    return CellFate{};
  };
  EXPECT_EQ(fate("mug/mug_handle").kind, CellFate::Kind::kKept);
  EXPECT_EQ(fate("mug/mug_handle").macro_cell, "mug/mug_handle");
  EXPECT_EQ(fate("bottle/bottle_cap").kind, CellFate::Kind::kMerged);
  EXPECT_EQ(fate("bottle/bottle_body").macro_cell, "bottle/(merged)");
  EXPECT_EQ(fate("pen/pen_body").kind, CellFate::Kind::kDropped);
  EXPECT_EQ(fate("pen/pen_cap").macro_cell, "");
  EXPECT_EQ(fate("kettle/kettle_lid").kind, CellFate::Kind::kDropped);
  EXPECT_EQ(fate("kettle/kettle_lid").cases, 29);
  EXPECT_EQ(plan.macro_cells, 2);
  EXPECT_EQ(plan.dropped_cases, 35);
  EXPECT_STREQ(CellFateName(CellFate::Kind::kMerged), "merged");

  // The singleton pen/pen_body violation moved the raw macro Viol by 1/6; planned, it is out of
  // the macro average (it stays in micro).
  const std::vector<ScoredCase> macro_cases = ApplyCellPlan(plan, cases);
  EXPECT_EQ(macro_cases.size(), cases.size() - 35);
  EXPECT_NEAR(scores::Macro(cases, Metric::kViol), 1.0 / 6.0, 1e-12);
  EXPECT_EQ(scores::Macro(macro_cases, Metric::kViol), 0.0);
  int merged = 0;
  for (const ScoredCase& c : macro_cases) merged += c.cell == "bottle/(merged)";
  EXPECT_EQ(merged, 32);

  // Floor 0 keeps every cell as it is.
  const CellPlan all = PlanCells(CellsOf(cases), 0);
  EXPECT_EQ(all.macro_cells, 6);
  EXPECT_EQ(ApplyCellPlan(all, cases).size(), cases.size());
}

TEST(BootstrapTest, WithinCellResamplingMatchesTheClosedFormVariance) {
  // Method a never violates; b violates at rate p_c in cell c of n = 60 cases. Resampling within
  // cells gives Var(macro_b − macro_a) = (1/C²) Σ_c p_c (1 − p_c) / n (the plug-in binomial
  // variance of each cell mean), so the 95 % interval is about ±1.96 σ around the difference.
  const int n = 60;
  const std::vector<int> violating = {30, 15, 6, 0};  // p = 0.5, 0.25, 0.1, 0
  std::vector<ScoredCase> a, b;
  double variance = 0;
  for (size_t c = 0; c < violating.size(); ++c) {
    const std::string cell = "cat" + std::to_string(c) + "/part";
    AddCell(cell, n, 0, &a);
    AddCell(cell, n, violating[c], &b);
    const double p = static_cast<double>(violating[c]) / n;
    variance += p * (1 - p) / n;
  }
  // A singleton cell: held fixed by every draw, it contributes no variance.
  AddCell("solo/part", 1, 0, &a);
  AddCell("solo/part", 1, 1, &b);
  const double cells = static_cast<double>(violating.size() + 1);
  variance /= cells * cells;
  const scores::BootstrapInterval d = scores::PairedBootstrap(a, b, Metric::kViol, 20000, 3);
  EXPECT_NEAR(d.difference, (0.5 + 0.25 + 0.1 + 0 + 1) / cells, 1e-12);
  const double half_width = 0.5 * (d.high - d.low);
  EXPECT_NEAR(half_width, 1.96 * std::sqrt(variance), 0.1 * 1.96 * std::sqrt(variance));
  // Three cells vary; the constant cell and the singleton do not.
  EXPECT_EQ(CellsContributingVariance(a, b, Metric::kViol), 3);
  EXPECT_EQ(CellsContributingVariance(a, a, Metric::kViol), 0);
}

TEST(DifficultyTest, MarginAndTouchingShareFromTheMiningRecords) {
  dataset::Dataset data;
  dataset::ObjectRecord mug;
  mug.id = "mug_0000";
  mug.category = "mug";
  mug.part_names = {"mug_body", "mug_handle"};
  data.objects.push_back(mug);
  // Four ground-truth grasps: two touch the handle (< 4 mm), two avoid it by 30 and 50 mm.
  for (float handle_m : {0.001f, 0.003f, 0.030f, 0.050f}) {
    dataset::GraspRecord g;
    g.object_id = mug.id;
    g.part_clearance_m = {0.001f, handle_m};
    data.grasps.push_back(g);
  }
  std::vector<EvalCase> cases;
  for (int grasp : {2, 3, 3}) {
    dataset::InstructionRecord r;
    r.grasp_index = grasp;
    r.object_id = mug.id;
    r.forbidden_part = "mug_handle";
    EvalCase c;
    c.id = static_cast<int>(data.neggrasp.size());
    c.object = 0;
    c.forbidden_label = 1;
    data.neggrasp.push_back(r);
    cases.push_back(c);
  }
  const Difficulty d = ComputeDifficulty(data, cases);
  EXPECT_EQ(d.cases, 3);
  EXPECT_NEAR(d.median_avoid_margin_mm, 50.0, 1e-4);  // of {30, 50, 50}
  EXPECT_EQ(d.object_part_pairs, 1);
  EXPECT_DOUBLE_EQ(d.median_touching_share, 0.5);
  EXPECT_DOUBLE_EQ(d.mean_touching_share, 0.5);
}

TEST(MeanSigmaTest, SampleStandardDeviation) {
  const MeanSigma s = MeanAndSigma({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.sigma, 1.0);
  EXPECT_EQ(s.n, 3);
  EXPECT_TRUE(std::isnan(MeanAndSigma({4.0}).sigma));
  EXPECT_DOUBLE_EQ(Quantile({3.f, 1.f, 2.f}, 0.5), 2.0);
}

}  // namespace
}  // namespace negrasp::eval
