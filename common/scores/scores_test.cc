#include "common/scores/scores.h"

#include <cmath>

#include "gtest/gtest.h"

namespace negrasp::scores {
namespace {

// Object: two parts on a line, part 0 at x in [0, 0.1), part 1 at x in [0.1, 0.2].
struct Line {
  std::vector<Eigen::Vector3f> points;
  std::vector<int> labels;
  Line() {
    for (int i = 0; i <= 200; ++i) {
      points.emplace_back(0.001f * i, 0.f, 0.f);
      labels.push_back(i < 100 ? 0 : 1);
    }
  }
};

TEST(ScoresTest, HandOnTargetOnlyIsCompliantSuccess) {
  Line line;
  // Hand points 2 mm above x in [0.02, 0.04]: touches part 0 only.
  std::vector<Eigen::Vector3f> hand;
  for (int i = 20; i <= 40; ++i) hand.emplace_back(0.001f * i, 0.002f, 0.f);
  CaseScore s = ScoreCase(hand, line.points, line.labels, /*forbidden=*/1, /*targets=*/{0}, 1);
  EXPECT_FALSE(s.viol);
  EXPECT_TRUE(s.hit);
  EXPECT_TRUE(s.contact);
  EXPECT_TRUE(s.csr);
  EXPECT_TRUE(s.tsr);
  EXPECT_FLOAT_EQ(s.cont, 0.f);
  EXPECT_NEAR(s.clear_m, std::hypot(0.1f - 0.04f, 0.002f), 1e-5);
}

TEST(ScoresTest, TouchingForbiddenPartIsViolationWithContamination) {
  Line line;
  std::vector<Eigen::Vector3f> hand;
  for (int i = 90; i <= 110; ++i) hand.emplace_back(0.001f * i, 0.001f, 0.f);
  CaseScore s = ScoreCase(hand, line.points, line.labels, 1, {0}, 1);
  EXPECT_TRUE(s.viol);
  EXPECT_FALSE(s.csr);
  EXPECT_FALSE(s.tsr);
  // Object points within 4 mm: x in ~[0.087, 0.113]; those with x >= 0.1 are forbidden.
  EXPECT_GT(s.cont, 0.4f);
  EXPECT_LT(s.cont, 0.6f);
}

TEST(ScoresTest, FarHandHasNoContact) {
  Line line;
  std::vector<Eigen::Vector3f> hand = {{0.05f, 0.05f, 0.f}};
  CaseScore s = ScoreCase(hand, line.points, line.labels, 1, {0}, 0);
  EXPECT_FALSE(s.contact);
  EXPECT_FALSE(s.hit);
  EXPECT_FALSE(s.csr);
  EXPECT_FLOAT_EQ(s.cont, 0.f);  // defined as 0 when nothing is contacted
}

TEST(ScoresTest, MacroAveragesCellsMicroAveragesCases) {
  std::vector<ScoredCase> cases;
  // Cell a: 3 cases, all violations; cell b: 1 case, no violation.
  for (int i = 0; i < 3; ++i)
    cases.push_back({"mug/mug_handle", CaseScore{.viol = true, .clear_m = 0.001f * i}});
  cases.push_back({"knife/knife_blade", CaseScore{.viol = false, .clear_m = 0.02f}});
  Aggregate agg = AggregateScores(cases);
  EXPECT_EQ(agg.cells, 2);
  EXPECT_DOUBLE_EQ(agg.macro[static_cast<int>(Metric::kViol)], 0.5);
  EXPECT_DOUBLE_EQ(agg.micro[static_cast<int>(Metric::kViol)], 0.75);
  // Clear: macro = mean of cell medians (0.001, 0.02); micro = median of all four.
  EXPECT_NEAR(agg.macro[static_cast<int>(Metric::kClear)], (0.001 + 0.02) / 2, 1e-7);
  EXPECT_NEAR(agg.micro[static_cast<int>(Metric::kClear)], (0.001 + 0.002) / 2, 1e-7);
}

TEST(ScoresTest, PairedBootstrapDetectsARealDifferenceAndNotANullOne) {
  std::vector<ScoredCase> a, b, same;
  for (int i = 0; i < 200; ++i) {
    const std::string cell = i % 2 ? "mug/mug_handle" : "pan/pan_handle";
    a.push_back({cell, CaseScore{.viol = i % 2 == 0}});   // 50 % violations
    b.push_back({cell, CaseScore{.viol = i % 10 == 0}});  // 10 %
    same.push_back(a.back());
  }
  BootstrapInterval d = PairedBootstrap(a, b, Metric::kViol, 2000, 7);
  EXPECT_LT(d.difference, -0.3);
  EXPECT_TRUE(d.excludes_zero());
  EXPECT_LT(d.high, 0);
  BootstrapInterval null = PairedBootstrap(a, same, Metric::kViol, 2000, 7);
  EXPECT_DOUBLE_EQ(null.difference, 0);
  EXPECT_FALSE(null.excludes_zero());
}

}  // namespace
}  // namespace negrasp::scores
