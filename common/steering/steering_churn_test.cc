// Algorithm 1 against the closed-form flow (steering_test_fixture.h): Eq. 6 (the churn step)
// and its deterministic limit.
#include <torch/torch.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "common/steering/steering_test_fixture.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::steering {
namespace {

TEST_F(SteeringTest, EtaZeroReproducesEulerOdeBitForBit) {
  SteeringConfig c = ConfigForMode(SteeringMode::kBestOfN);
  c.seed = 7;
  const SteeringResult r = MustRun(c);

  // Independent reference: x ~ N(0, I) as the first draw of the seeded generator, then x += v dt.
  auto field = Field();
  at::Generator gen = MakeSteeringGenerator(7);
  at::Tensor x = at::randn({c.num_particles, kStateDim}, gen, torch::kFloat);
  const float dt = 1.f / c.num_steps;
  for (int i = 0; i < c.num_steps; ++i) {
    const float t = static_cast<float>(i) * dt;
    const at::Tensor v =
        GaussianFlowField::ExactVelocity(x, t, field->mean(Prompt::kA), field->stddev(Prompt::kA));
    x = x + v * dt;
  }
  EXPECT_TRUE(torch::equal(r.states, x));

  // The same with churn on must differ (the comparison above can fail).
  SteeringConfig churned = c;
  churned.churn_eta = 0.1f;
  EXPECT_FALSE(torch::equal(MustRun(churned).states, x));
}

TEST_F(SteeringTest, ChurnStepAtEtaZeroIsEulerAndDrawsNothing) {
  at::Generator g1 = MakeSteeringGenerator(3), g2 = MakeSteeringGenerator(3);
  const at::Tensor x = at::randn({16, kStateDim}, g1, torch::kFloat);
  const at::Tensor v = at::randn({16, kStateDim}, g1, torch::kFloat);
  (void)at::randn({16, kStateDim}, g2, torch::kFloat);
  (void)at::randn({16, kStateDim}, g2, torch::kFloat);
  const at::Tensor out = ChurnStep(x, v, 0.4f, 0.04f, 0.f, g1);
  EXPECT_TRUE(torch::equal(out, x + v * 0.04f));
  EXPECT_TRUE(torch::equal(EulerStep(x, v, 0.04f), x + v * 0.04f));
  // g1 advanced exactly like g2, which never saw ChurnStep.
  EXPECT_TRUE(torch::equal(at::randn({4}, g1, torch::kFloat), at::randn({4}, g2, torch::kFloat)));
}

TEST_F(SteeringTest, ChurnStepFormula) {
  at::Generator g = MakeSteeringGenerator(5), noise_gen = MakeSteeringGenerator(5);
  const at::Tensor x = torch::linspace(-1, 1, 2 * kStateDim).reshape({2, kStateDim});
  const at::Tensor v = torch::linspace(2, -3, 2 * kStateDim).reshape({2, kStateDim});
  const float t = 0.3f, dt = 0.05f, eta = 0.2f;
  const at::Tensor eps = at::randn({2, kStateDim}, noise_gen, torch::kFloat);
  const at::Tensor expected =
      x + (v - eta * (x - t * v)) * dt + std::sqrt(2.f * eta * (1.f - t) * dt) * eps;
  EXPECT_TRUE(torch::allclose(ChurnStep(x, v, t, dt, eta, g), expected, 1e-6, 1e-6));
}

// Integrates Eq. 6 with the exact velocity and returns the particles at t = 1. `drift` = false
// drops the −η ε̂ correction (a deliberately wrong scheme, to show the test has power).
at::Tensor IntegrateChurn(const GaussianFlowField& field, int n, int steps, float eta, bool drift,
                          uint64_t seed) {
  at::Generator gen = MakeSteeringGenerator(seed);
  at::Tensor x = at::randn({n, kStateDim}, gen, torch::kFloat);
  const float dt = 1.f / steps;
  for (int i = 0; i < steps; ++i) {
    const float t = static_cast<float>(i) * dt;
    const at::Tensor v =
        GaussianFlowField::ExactVelocity(x, t, field.mean(Prompt::kA), field.stddev(Prompt::kA));
    if (drift) {
      x = ChurnStep(x, v, t, dt, eta, gen);
    } else {
      x = x + v * dt +
          std::sqrt(2.f * eta * (1.f - t) * dt) * at::randn(x.sizes(), gen, x.options());
    }
  }
  return x;
}

struct MomentErrors {
  double max_mean_z = 0;      // max over dims of |mean − μ| / (σ / √n).
  double max_var_rel = 0;     // max over dims of |var / σ² − 1|.
  double mean_var_ratio = 0;  // average var / σ².
  double max_abs_corr = 0;    // max |corr| over neighbouring dimension pairs.
};

MomentErrors Moments(const at::Tensor& x, const GaussianFlowField& field) {
  const at::Tensor mu = field.mean(Prompt::kA).squeeze(0).to(torch::kDouble);
  const at::Tensor sd = field.stddev(Prompt::kA).squeeze(0).to(torch::kDouble);
  const at::Tensor xd = x.to(torch::kDouble);
  const double n = static_cast<double>(x.size(0));
  const at::Tensor mean = xd.mean(0);
  const at::Tensor var = xd.var(0);
  MomentErrors e;
  e.max_mean_z = ((mean - mu).abs() / (sd / std::sqrt(n))).max().item<double>();
  const at::Tensor ratio = var / (sd * sd);
  e.max_var_rel = (ratio - 1).abs().max().item<double>();
  e.mean_var_ratio = ratio.mean().item<double>();
  const at::Tensor z = (xd - mean) / var.sqrt();
  const at::Tensor corr = (z.narrow(1, 0, kStateDim - 1) * z.narrow(1, 1, kStateDim - 1)).mean(0);
  e.max_abs_corr = corr.abs().max().item<double>();
  return e;
}

TEST_F(SteeringTest, ChurnKeepsTheMarginalAtTimeOne) {
  auto field = Field();
  constexpr int kN = 4000, kSteps = 200;
  // Tolerances: 5 standard errors (mean: σ/√n; variance: σ²√(2/n) ≈ 0.022σ²) plus a small
  // allowance for the O(1/S) discretisation error.
  const double var_tol = 5.0 * std::sqrt(2.0 / kN) + 0.03;
  const double corr_tol = 5.0 / std::sqrt(static_cast<double>(kN));
  for (float eta : {0.f, 0.1f, 0.5f}) {
    const MomentErrors e = Moments(IntegrateChurn(*field, kN, kSteps, eta, true, 11), *field);
    std::printf(
        "eta %.2f: max mean z %.2f, max |var ratio - 1| %.4f (tol %.4f), mean var ratio %.4f, max "
        "|corr| %.4f (tol %.4f)\n",
        eta, e.max_mean_z, e.max_var_rel, var_tol, e.mean_var_ratio, e.max_abs_corr, corr_tol);
    EXPECT_LT(e.max_mean_z, 5.0) << "eta " << eta;
    EXPECT_LT(e.max_var_rel, var_tol) << "eta " << eta;
    EXPECT_LT(e.max_abs_corr, corr_tol) << "eta " << eta;
  }
  // Without the drift correction the same noise inflates the spread: the check above has power.
  const MomentErrors wrong = Moments(IntegrateChurn(*field, kN, kSteps, 0.5f, false, 11), *field);
  std::printf("no drift correction, eta 0.5: max |var ratio - 1| %.4f, mean var ratio %.4f\n",
              wrong.max_var_rel, wrong.mean_var_ratio);
  EXPECT_GT(wrong.max_var_rel, var_tol);
  EXPECT_GT(wrong.mean_var_ratio, 1.0 + var_tol);
}

}  // namespace
}  // namespace negrasp::steering
