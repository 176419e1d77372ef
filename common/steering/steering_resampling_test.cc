// Algorithm 1 against the closed-form flow (steering_test_fixture.h): the potential, the
// max-potential weights and resampling (Eq. 4-5).
#include <torch/torch.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "common/steering/steering_test_fixture.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::steering {
namespace {

TEST_F(SteeringTest, PotentialMatchesEquation4) {
  EXPECT_EQ(Psi(0.01f, 0.02f), 0.5f);
  EXPECT_EQ(Psi(-1.f, 0.02f), 0.f);
  EXPECT_EQ(Psi(kInf, 0.02f), 1.f);
  EXPECT_TRUE(std::isnan(Psi(kNaN, 0.02f)));
  const std::vector<float> phi =
      Potential({0.f, 0.01f, 0.05f, kInf, kNaN}, {0.f, 0.015f, 0.f, kInf, 0.f}, 0.02f, 0.03f);
  EXPECT_FLOAT_EQ(phi[0], 0.5f * 0.f + 0.5f * 1.f);  // on F, on O.
  EXPECT_FLOAT_EQ(phi[1], 0.5f * 0.5f + 0.5f * 0.5f);
  EXPECT_FLOAT_EQ(phi[2], 1.f);   // clear of F, touching O: the best.
  EXPECT_FLOAT_EQ(phi[3], 0.5f);  // no occupied slot.
  EXPECT_TRUE(std::isnan(phi[4]));
}

TEST_F(SteeringTest, MaxPotentialWeightsMatchEquation5) {
  const std::vector<float> phi = {0.2f, 0.5f, 0.9f, kNaN};
  const std::vector<double> w = MaxPotentialWeights(phi, 20.f);
  EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12);
  EXPECT_EQ(w[3], 0.0);
  EXPECT_NEAR(w[2] / w[1], std::exp(20.0 * (0.9 - 0.5)), 1e-6 * std::exp(8.0));
  EXPECT_NEAR(w[1] / w[0], std::exp(20.0 * (0.5 - 0.2)), 1e-6 * std::exp(6.0));
  // No overflow at absurd λ; λ = 0 and all-NaN are uniform.
  const std::vector<double> sharp = MaxPotentialWeights({0.1f, 1.f}, 1e6f);
  EXPECT_EQ(sharp[1], 1.0);
  EXPECT_EQ(sharp[0], 0.0);
  for (double x : MaxPotentialWeights({0.1f, 0.9f}, 0.f)) EXPECT_EQ(x, 0.5);
  for (double x : MaxPotentialWeights({kNaN, kNaN}, 20.f)) EXPECT_EQ(x, 0.5);
  EXPECT_NEAR(EffectiveSampleSize(std::vector<double>(16, 1.0 / 16)), 16.0, 1e-9);
  EXPECT_NEAR(EffectiveSampleSize({0.0, 1.0, 0.0}), 1.0, 1e-12);
}

TEST_F(SteeringTest, ResamplingFollowsTheWeights) {
  constexpr int kN = 16, kDraws = 2000;
  std::vector<float> phi(kN);
  for (int k = 0; k < kN; ++k) phi[k] = static_cast<float>(k) / (kN - 1);
  const std::vector<double> w = MaxPotentialWeights(phi, 3.f);
  at::Generator gen = MakeSteeringGenerator(99);
  std::vector<double> counts(kN, 0.0);
  for (int d = 0; d < kDraws; ++d) {
    const std::vector<int64_t> anc = DrawAncestors(w, gen);
    ASSERT_EQ(static_cast<int>(anc.size()), kN);
    EXPECT_TRUE(std::is_sorted(anc.begin(), anc.end()));
    for (int64_t a : anc) counts[a] += 1.0;
  }
  const double total = static_cast<double>(kN) * kDraws;
  double chi2 = 0, chi2_uniform = 0;
  for (int k = 0; k < kN; ++k) {
    const double e = total * w[k];
    chi2 += (counts[k] - e) * (counts[k] - e) / e;
    const double u = total / kN;
    chi2_uniform += (counts[k] - u) * (counts[k] - u) / u;
  }
  // χ² with 15 degrees of freedom: 37.7 is the 0.999 quantile.
  EXPECT_LT(chi2, 37.7);
  EXPECT_GT(chi2_uniform, 1000.0);  // the counts are far from ignoring the weights.
}

// Systematic resampling gives particle k floor(N w_k) or ceil(N w_k) copies (so flat weights keep
// every particle once), never draws a zero weight, and is unbiased over many offsets.
TEST_F(SteeringTest, SystematicResamplingKeepsEveryShareWithinOneCopy) {
  constexpr int kN = 16, kDraws = 2000;
  at::Generator gen = MakeSteeringGenerator(7);
  const std::vector<double> flat(kN, 1.0 / kN);
  std::vector<int64_t> identity(kN);
  for (int k = 0; k < kN; ++k) identity[k] = k;
  EXPECT_EQ(DrawAncestors(flat, gen, ResamplingScheme::kSystematic), identity);

  std::vector<float> phi(kN);
  for (int k = 0; k < kN; ++k) phi[k] = static_cast<float>(k) / (kN - 1);
  std::vector<double> w = MaxPotentialWeights(phi, 3.f);
  w[0] = w[kN - 1] = 0.0;  // zero weights at both ends
  double sum = 0.0;
  for (double x : w) sum += x;
  for (double& x : w) x /= sum;
  std::vector<double> mean(kN, 0.0);
  for (int d = 0; d < kDraws; ++d) {
    const std::vector<int64_t> anc = DrawAncestors(w, gen, ResamplingScheme::kSystematic);
    ASSERT_EQ(static_cast<int>(anc.size()), kN);
    EXPECT_TRUE(std::is_sorted(anc.begin(), anc.end()));
    std::vector<int> copies(kN, 0);
    for (int64_t a : anc) ++copies[a];
    for (int k = 0; k < kN; ++k) {
      EXPECT_GE(copies[k], static_cast<int>(std::floor(kN * w[k] - 1e-9))) << k;
      EXPECT_LE(copies[k], static_cast<int>(std::ceil(kN * w[k] + 1e-9))) << k;
      mean[k] += copies[k] / static_cast<double>(kDraws);
    }
  }
  EXPECT_EQ(mean[0], 0.0);
  EXPECT_EQ(mean[kN - 1], 0.0);
  // Unbiased: the mean number of copies is N w_k (a copy count varies by at most one).
  for (int k = 0; k < kN; ++k) EXPECT_NEAR(mean[k], kN * w[k], 0.05) << k;
}

TEST_F(SteeringTest, ResamplingCarriesStateVelocityAndPhiMax) {
  ParticleSet p;
  p.x = torch::arange(4, torch::kFloat).unsqueeze(1).repeat({1, kStateDim});
  p.v = -p.x;
  p.phi_max = {0.f, 0.1f, 0.2f, 0.3f};
  at::Generator gen = MakeSteeringGenerator(1);
  auto anc = Resample({0.0, 0.5, 0.0, 0.5}, ResamplingScheme::kMultinomial, gen, &p);
  ASSERT_TRUE(anc.ok());
  for (int k = 0; k < 4; ++k) {
    const int64_t a = (*anc)[k];
    EXPECT_TRUE(a == 1 || a == 3);
    EXPECT_EQ(p.x[k][0].item<float>(), static_cast<float>(a));
    EXPECT_EQ(p.v[k][59].item<float>(), -static_cast<float>(a));
    EXPECT_EQ(p.phi_max[k], 0.1f * a);
  }
  EXPECT_EQ(Resample({1.0, 0.0}, ResamplingScheme::kSystematic, gen, &p).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Resample({0.0, 0.0, 0.0, 0.0}, ResamplingScheme::kSystematic, gen, &p).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST_F(SteeringTest, PhiMaxIsTheRunningMaximumAlongTheAncestry) {
  SteeringConfig c = ConfigForMode(SteeringMode::kFull);
  // At t = 0 the look-ahead is exactly the data mean (v = μ − x), so every particle starts with
  // the same credit; later checkpoints see some particles drift toward F and score lower.
  c.resample_steps = {0, 12, 18};
  const SteeringResult r = MustRun(c);
  const SteeringDiagnostics& d = r.diagnostics;
  ASSERT_EQ(d.resampling.size(), 3u);
  std::vector<float> pm(c.num_particles, 0.f);
  bool max_mattered = false;
  for (const ResamplingEvent& e : d.resampling) {
    const std::vector<float>& phi = d.phi[e.step];
    for (int k = 0; k < c.num_particles; ++k) {
      if (pm[k] > phi[k]) max_mattered = true;
      pm[k] = std::max(pm[k], phi[k]);
    }
    EXPECT_EQ(e.phi_max, pm) << "step " << e.step;
    EXPECT_EQ(e.weights, MaxPotentialWeights(pm, c.lambda));
    EXPECT_NEAR(e.ess, EffectiveSampleSize(e.weights), 1e-12);
    std::vector<float> carried(c.num_particles);
    for (int k = 0; k < c.num_particles; ++k) carried[k] = pm[e.ancestors[k]];
    pm = carried;
  }
  EXPECT_EQ(r.phi_max, pm);   // no update at steps outside R.
  EXPECT_TRUE(max_mattered);  // some particle kept credit from an earlier checkpoint.
}

TEST_F(SteeringTest, CfgReportsPhiMaxWithoutResampling) {
  // Φ_max is updated at the steps of R even when resampling is off; nothing is permuted.
  const SteeringResult r = MustRun(ConfigForMode(SteeringMode::kCfg));
  EXPECT_TRUE(r.diagnostics.resampling.empty());
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(r.phi_max[k], std::max({0.f, r.diagnostics.phi[10][k], r.diagnostics.phi[20][k]}))
        << k;
  }
}

TEST_F(SteeringTest, DuplicatesStayIdenticalWithoutChurnAndSplitWithIt) {
  SteeringConfig c = ConfigForMode(SteeringMode::kSmc);
  c.lambda = 200.f;  // sharp weights force duplicates.
  const SteeringResult det = MustRun(c);
  ASSERT_EQ(det.diagnostics.resampling.size(), 2u);
  const int after_first = det.diagnostics.resampling[0].unique_ancestors;
  ASSERT_LT(after_first, c.num_particles);
  for (int i = 10; i < 20; ++i) EXPECT_EQ(det.diagnostics.unique_particles[i], after_first) << i;
  const int after_second = det.diagnostics.resampling[1].unique_ancestors;
  for (int i = 20; i < 25; ++i) EXPECT_LE(det.diagnostics.unique_particles[i], after_second) << i;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(det.diagnostics.unique_particles[i], c.num_particles);

  SteeringConfig churned = c;
  churned.churn_eta = 0.1f;
  const SteeringResult full = MustRun(churned);
  ASSERT_LT(full.diagnostics.resampling[0].unique_ancestors, c.num_particles);
  for (int i = 0; i < c.num_steps; ++i) {
    EXPECT_EQ(full.diagnostics.unique_particles[i], c.num_particles) << i;
  }

  // Directly: twins under one churn step.
  at::Generator gen = MakeSteeringGenerator(2);
  const at::Tensor twins = torch::ones({2, kStateDim});
  const at::Tensor v = torch::ones({2, kStateDim});
  EXPECT_EQ(CountUniqueParticles(ChurnStep(twins, v, 0.5f, 0.04f, 0.f, gen)), 1);
  EXPECT_EQ(CountUniqueParticles(ChurnStep(twins, v, 0.5f, 0.04f, 0.1f, gen)), 2);

  // Copies a few ulps apart are one particle; 1e-3 apart (normalised) are two.
  at::Tensor near = twins.clone();
  near[1][7] = std::nextafter(1.f, 2.f);
  EXPECT_EQ(CountUniqueParticles(near), 1);
  near[1][7] = 1.001f;
  EXPECT_EQ(CountUniqueParticles(near), 2);
  EXPECT_EQ(CountUniqueParticles(near, /*tolerance=*/0.01f), 1);
}

}  // namespace
}  // namespace negrasp::steering
