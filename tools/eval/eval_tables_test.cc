// The paper's sweep tables as methods, and the churn equivalence check on cases with known
// differences.
#include "tools/eval/eval_tables.h"

#include <gtest/gtest.h>

#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/steering/steering_config.h"
#include "tools/eval/eval_methods.h"

namespace negrasp::eval {
namespace {

using scores::Metric;
using scores::ScoredCase;

TEST(PaperSweepTablesTest, EveryBlockHoldsTheFinalConfigurationOnceAndParses) {
  int blocks = 0;
  for (const SweepTable& t : PaperSweepTables()) {
    for (const SweepBlock& b : t.blocks) {
      ++blocks;
      int finals = 0;
      std::set<std::string> methods;
      for (const SweepRow& r : b.rows) {
        finals += r.method == "full";
        EXPECT_TRUE(methods.insert(r.method).second) << b.axis << " repeats " << r.method;
        EXPECT_TRUE(MethodConfig(r.method).ok()) << r.method;
      }
      EXPECT_EQ(finals, 1) << b.axis;
      EXPECT_GE(b.rows.size(), 3u) << b.axis;
    }
  }
  EXPECT_EQ(blocks, 9);  // Table 3: R, w; Table 5: N, λ, η, gate, window, τ, δ
}

// The "(final)" labels name the sampler's defaults; a changed default must change the label.
TEST(PaperSweepTablesTest, TheFinalRowsLabelsAreTheSamplersDefaults) {
  const steering::SteeringConfig d;
  std::string expected[] = {
      absl::StrCat("R = {", d.resample_steps[0], ", ", d.resample_steps[1], "} (n = 2, final)"),
      absl::StrFormat("w = %g (final)", d.guidance_weight),
      absl::StrCat("N = ", d.num_particles, " (final)"),
      absl::StrFormat("λ = %g (final)", d.lambda),
      absl::StrFormat("η = %g (final)", d.churn_eta),
      absl::StrFormat("gate = %g (final)", 1000 * d.gate_m),
      absl::StrCat("[", d.window_lo, ", ", d.window_hi, "] (final)"),
      absl::StrFormat("τ = %g (final)", 1000 * d.tau_m),
      absl::StrFormat("δ = %g (final)", 1000 * d.delta_m)};
  ASSERT_EQ(d.resample_steps.size(), 2u);
  int k = 0;
  for (const SweepTable& t : PaperSweepTables()) {
    for (const SweepBlock& b : t.blocks) {
      for (const SweepRow& r : b.rows) {
        if (r.method == "full") {
          EXPECT_EQ(r.label, expected[k]) << b.axis;
        }
      }
      ++k;
    }
  }
  EXPECT_EQ(k, 9);
}

TEST(PaperSweepTablesTest, SweepMethodsAreUniqueAndLeaveOutTheReferenceRows) {
  const std::vector<std::string> methods = SweepMethods();
  const std::set<std::string> unique(methods.begin(), methods.end());
  EXPECT_EQ(unique.size(), methods.size());
  EXPECT_EQ(unique.count("full"), 0u);
  EXPECT_EQ(unique.count("bon"), 0u);
  EXPECT_EQ(unique.count("full@N=2"), 1u);
  EXPECT_EQ(unique.count("bon@eta=0.3"), 1u);
  // 28 swept settings of the two tables and four churned rows of the check.
  EXPECT_EQ(methods.size(), 32u);
}

// Two cells of 40 cases; `viol_every` marks every k-th case as violating (0: none).
std::vector<ScoredCase> Cases(int viol_every, float spread_m) {
  std::vector<ScoredCase> out;
  for (int i = 0; i < 80; ++i) {
    ScoredCase c;
    c.cell = i < 40 ? "mug/mug_handle" : "knife/knife_blade";
    c.score.viol = viol_every > 0 && i % viol_every == 0;
    c.score.csr = !c.score.viol;
    c.score.stable = 1;
    c.score.tsr = !c.score.viol;
    c.score.particle_spread_m = spread_m + 0.001f * (i % 5);
    out.push_back(c);
  }
  return out;
}

TEST(CheckEquivalenceTest, IdenticalRunsAreEquivalentOnEveryMetric) {
  const auto base = Cases(10, 0.02f);
  const std::vector<EquivalenceTest> tests = CheckEquivalence(base, base, {}, 2000, 1);
  ASSERT_EQ(tests.size(), 4u);
  for (const EquivalenceTest& t : tests) {
    EXPECT_TRUE(t.equivalent) << scores::MetricName(t.metric);
    EXPECT_EQ(t.interval.low, 0);
    EXPECT_EQ(t.interval.high, 0);
  }
}

TEST(CheckEquivalenceTest, AShiftBeyondTheMarginFailsAndTheSpreadMarginIsRelative) {
  const auto base = Cases(0, 0.02f);
  // Every 4th case violates: Viol. +25 points, far past the 2-point margin.
  const auto violating = Cases(4, 0.02f);
  for (const EquivalenceTest& t : CheckEquivalence(base, violating, {}, 2000, 1)) {
    if (t.metric == Metric::kViol || t.metric == Metric::kCsr || t.metric == Metric::kTsr) {
      EXPECT_FALSE(t.equivalent) << scores::MetricName(t.metric);
      EXPECT_GT(std::abs(t.interval.difference), 0.2);
    } else {
      EXPECT_TRUE(t.equivalent);  // same spread
    }
  }
  // Spread 20 % lower: outside ± 10 % of the reference's; 5 % lower: inside.
  auto spread_test = [&](float spread_m) {
    for (const EquivalenceTest& t : CheckEquivalence(base, Cases(0, spread_m), {}, 2000, 1)) {
      if (t.metric == Metric::kParticleSpread) return t;
    }
    return EquivalenceTest{};
  };
  const double reference = scores::Macro(base, Metric::kParticleSpread);
  const EquivalenceTest far = spread_test(0.02f - 0.2f * static_cast<float>(reference));
  EXPECT_EQ(far.metric, Metric::kParticleSpread);
  EXPECT_FALSE(far.equivalent);
  EXPECT_NEAR(far.margin, 0.1 * reference, 1e-9);
  EXPECT_TRUE(spread_test(0.02f - 0.05f * static_cast<float>(reference)).equivalent);
}

TEST(CheckEquivalenceTest, VerdictSeparatesDistortionFromTooFewCases) {
  const auto base = Cases(0, 0.02f);
  EXPECT_EQ(Verdict(CheckEquivalence(base, base, {}, 2000, 1)), EquivalenceVerdict::kPasses);
  // +25 points of violation in every cell: the interval lies wholly beyond the margin.
  const std::vector<EquivalenceTest> far = CheckEquivalence(base, Cases(4, 0.02f), {}, 2000, 1);
  EXPECT_TRUE(far[0].distorted);
  EXPECT_EQ(Verdict(far), EquivalenceVerdict::kFails);
  // One violating case in 80: the difference (+1.25 points) is inside a 1.5-point margin but its
  // interval reaches past it, so the cases cannot tell.
  auto one = base;
  one[0].score.viol = true;
  one[0].score.csr = one[0].score.tsr = false;
  EquivalenceMargins tight;
  tight.viol = 0.015;
  const std::vector<EquivalenceTest> straddling = CheckEquivalence(base, one, tight, 2000, 1);
  EXPECT_FALSE(straddling[0].equivalent);
  EXPECT_FALSE(straddling[0].distorted);
  EXPECT_EQ(Verdict(straddling), EquivalenceVerdict::kInconclusive);
  EXPECT_STREQ(VerdictName(EquivalenceVerdict::kInconclusive), "inconclusive");
}

TEST(CheckEquivalenceTest, MetricsWithoutDataAreLeftOut) {
  auto base = Cases(10, 0.02f);
  for (ScoredCase& c : base) {
    c.score.stable = -1;
    c.score.particle_spread_m = std::numeric_limits<float>::quiet_NaN();
  }
  const std::vector<EquivalenceTest> tests = CheckEquivalence(base, base, {}, 500, 1);
  ASSERT_EQ(tests.size(), 2u);
  EXPECT_EQ(tests[0].metric, Metric::kViol);
  EXPECT_EQ(tests[1].metric, Metric::kCsr);
}

}  // namespace
}  // namespace negrasp::eval
