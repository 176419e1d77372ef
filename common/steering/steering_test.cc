// Tests of Algorithm 1 against a flow whose exact velocity is known in closed form
// (GaussianFlowField): they check the mathematics of steering, not a trained network.
#include "common/steering/steering.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <vector>

#include "common/steering/gaussian_flow.h"
#include "common/steering/gaussian_scene.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::steering {
namespace {

using geometry::PointKdTree;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::vector<float> ToVector(const at::Tensor& t) {
  const at::Tensor c = t.to(torch::kFloat).contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

// A target whose first slots_m.size() contact slots sit at `slots_m` (metres) and are occupied,
// the others empty; pose dimensions have distinct means and spreads.
GaussianTarget MakeTarget(const std::vector<Eigen::Vector3f>& slots_m, float contact_std_m) {
  GaussianTarget g = UniformTarget(1.f);
  for (int i = 0; i < kGraspDim; ++i) {
    g.mean[i] = std::sin(1.7f * i);
    g.stddev[i] = 0.3f + 0.04f * i;
  }
  SetContactSlots(slots_m, contact_std_m / kSceneContactScale_m, &g);
  return g;
}

class SteeringTest : public ::testing::Test {
 protected:
  SteeringTest()
      : codec_(SceneCodec()),
        object_(SpherePoints(2000, kRadius)),
        forbidden_(Cap(SpherePoints(2000, kRadius))),
        far_forbidden_(std::vector<Eigen::Vector3f>{{10.f, 10.f, 10.f}}) {
    // Prompt A reaches around the sphere, one slot 1.5 cm below the forbidden cap; prompt B
    // ("by the forbidden part") grasps the cap itself.
    target_a_ = MakeTarget(
        {{kRadius, 0, 0}, {0, kRadius, 0}, {-kRadius, 0, 0}, {0.035f, 0.f, 0.035f}}, 0.01f);
    target_b_ = MakeTarget(
        {{0.02f, 0, 0.045f}, {0, 0.02f, 0.045f}, {-0.02f, 0, 0.045f}, {0, 0, kRadius}}, 0.01f);
  }

  static std::vector<Eigen::Vector3f> Cap(std::vector<Eigen::Vector3f> pts) {
    pts.erase(std::remove_if(pts.begin(), pts.end(),
                             [](const Eigen::Vector3f& p) { return p.z() < 0.04f; }),
              pts.end());
    return pts;
  }

  std::unique_ptr<GaussianFlowField> Field() {
    return *GaussianFlowField::Create(target_a_, target_b_);
  }

  absl::StatusOr<SteeringResult> Run(const SteeringConfig& config, VelocityField* field,
                                     const PointKdTree* forbidden = nullptr,
                                     const SamplerOptions& options = {}) {
    const PointKdTree& f = forbidden ? *forbidden : forbidden_;
    return RunSteeredSampler(*field, config, codec_, f, object_,
                             MakeContactProxyGeometryFn(f, object_), options);
  }

  SteeringResult MustRun(const SteeringConfig& config, const PointKdTree* forbidden = nullptr,
                         const SamplerOptions& options = {}) {
    auto field = Field();
    auto r = Run(config, field.get(), forbidden, options);
    EXPECT_TRUE(r.ok()) << r.status();
    return r.ok() ? *std::move(r) : SteeringResult();
  }

  static constexpr float kRadius = 0.05f;
  StateCodec codec_;
  PointKdTree object_;
  PointKdTree forbidden_;
  PointKdTree far_forbidden_;
  GaussianTarget target_a_, target_b_;
};

// ---------------------------------------------------------------------------------------------
// Eq. 6 and the deterministic limit.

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

// ---------------------------------------------------------------------------------------------
// Eq. 2-3.

TEST_F(SteeringTest, LookaheadIsOneEulerStepToTimeOne) {
  const at::Tensor x = torch::randn({5, kStateDim});
  const at::Tensor v = torch::randn({5, kStateDim});
  const at::Tensor xc = LookaheadContacts(x, v, 0.3f);
  ASSERT_EQ(xc.sizes(), (std::vector<int64_t>{5, kContactDim}));
  EXPECT_TRUE(torch::allclose(xc, x.narrow(1, kContactOffset, kContactDim) +
                                      0.7f * v.narrow(1, kContactOffset, kContactDim)));
}

TEST_F(SteeringTest, ContactDistanceCountsOnlyOccupiedSlots) {
  // Particle 0: slot 0 sits on the cap but is empty; slot 1 is occupied 0.1 m from the object.
  // Particle 1: nothing occupied. Particle 2: occupied slot with a NaN coordinate.
  at::Tensor c = torch::zeros({3, kContactDim});
  c.fill_(-1.f);  // occupancy −1 → 0 after de-normalisation; xyz −0.05 m, irrelevant.
  auto set_slot = [&](int k, int s, Eigen::Vector3f p_m, bool occupied) {
    for (int d = 0; d < 3; ++d) c[k][s * kContactSlotDim + d] = p_m[d] / kSceneContactScale_m;
    c[k][s * kContactSlotDim + 3] = occupied ? 1.f : -1.f;
  };
  set_slot(0, 0, {0.f, 0.f, kRadius}, false);
  set_slot(0, 1, {kRadius + 0.1f, 0.f, 0.f}, true);
  set_slot(2, 3, {kNaN, 0.f, 0.f}, true);
  const std::vector<float> d_obj = ContactSetDistance(c, codec_, object_);
  EXPECT_NEAR(d_obj[0], 0.1f, 1e-4f);
  EXPECT_EQ(d_obj[1], kInf);
  EXPECT_TRUE(std::isnan(d_obj[2]));
  // The same contacts with the identity codec are different points: the codec is honoured.
  EXPECT_GT(std::abs(ContactSetDistance(c, StateCodec(), object_)[0] - d_obj[0]), 0.01f);
  // Distance to F for particle 0 ignores the empty slot lying on F.
  EXPECT_GT(ContactSetDistance(c, codec_, forbidden_)[0], 0.1f);
  EXPECT_EQ(ContactSetDistance(c, codec_, PointKdTree({}))[0], kInf);
}

TEST_F(SteeringTest, OrthIsOrthogonalPerParticle) {
  constexpr int kN = 64;
  at::Tensor g = torch::randn({kN, kContactDim}, torch::kDouble);
  at::Tensor a = torch::randn({kN, kContactDim}, torch::kDouble);
  // Rows of very different scale: a batch-wide projection cannot be orthogonal row by row.
  const at::Tensor scale =
      torch::pow(10.0, torch::arange(kN, torch::kDouble).fmod(5) - 2).unsqueeze(1);
  a = a * scale;
  g = g + 0.5 * a;  // g has a real component along a.
  const at::Tensor out = Orth(g, a);
  auto row_cos = [&](const at::Tensor& u) {
    return ((u * a).sum(1) / (u.norm(2, 1) * a.norm(2, 1))).abs();
  };
  EXPECT_LT(row_cos(out).max().item<double>(), 1e-9);
  // g − orth(g, a) is parallel to a (the removed part is the projection).
  const at::Tensor removed = g - out;
  EXPECT_GT(row_cos(removed).min().item<double>(), 1.0 - 1e-9);

  // The batch-mixing mistake (one dot product over all particles) fails the same criterion.
  const at::Tensor batch_out = g - ((g * a).sum() / (a * a).sum()) * a;
  EXPECT_GT(row_cos(batch_out).max().item<double>(), 1e-3);

  // a = 0 leaves g unchanged; float rows work too.
  at::Tensor a0 = torch::zeros({2, kContactDim});
  at::Tensor g0 = torch::randn({2, kContactDim});
  EXPECT_TRUE(torch::equal(Orth(g0, a0), g0));
}

TEST_F(SteeringTest, GuidanceTouchesOnlyGatedContactChannels) {
  const at::Tensor v_a = torch::randn({6, kStateDim});
  const at::Tensor v_b_all = torch::randn({6, kStateDim});
  const std::vector<float> d_f = {0.01f, 0.2f, kInf, 0.049f, kNaN, 0.05f};
  const at::Tensor rows = GatedRows(d_f, 0.05f);
  ASSERT_EQ(ToVector(rows.to(torch::kFloat)), (std::vector<float>{0.f, 3.f}));
  const at::Tensor v = ApplyGatedGuidance(v_a, v_b_all.index_select(0, rows), rows, 4.f);
  for (int k : {1, 2, 4, 5}) EXPECT_TRUE(torch::equal(v[k], v_a[k])) << k;
  EXPECT_TRUE(torch::equal(v.narrow(1, 0, kGraspDim), v_a.narrow(1, 0, kGraspDim)));
  for (int k : {0, 3}) {
    const at::Tensor vc_a = v_a[k].narrow(0, kContactOffset, kContactDim).unsqueeze(0);
    const at::Tensor vc_b = v_b_all[k].narrow(0, kContactOffset, kContactDim).unsqueeze(0);
    const at::Tensor expect = vc_a + 4.f * Orth(vc_a - vc_b, vc_a);
    EXPECT_TRUE(torch::allclose(v[k].narrow(0, kContactOffset, kContactDim).unsqueeze(0), expect));
    EXPECT_FALSE(torch::equal(v[k], v_a[k]));
  }
}

TEST_F(SteeringTest, GateOffWhenFarFromForbiddenRegion) {
  // F 17 m away: the gate never fires, prompt B is never evaluated, and CFG equals best-of-N.
  auto field = Field();
  auto cfg = Run(ConfigForMode(SteeringMode::kCfg), field.get(), &far_forbidden_);
  ASSERT_TRUE(cfg.ok()) << cfg.status();
  EXPECT_EQ(field->rows_b(), 0);
  for (float rate : cfg->diagnostics.guidance_fire_rate) EXPECT_EQ(rate, 0.f);
  const SteeringResult bon = MustRun(ConfigForMode(SteeringMode::kBestOfN), &far_forbidden_);
  EXPECT_TRUE(torch::equal(cfg->states, bon.states));

  // Near F it does fire (the assertions above can fail).
  auto near_field = Field();
  auto near = Run(ConfigForMode(SteeringMode::kCfg), near_field.get());
  ASSERT_TRUE(near.ok());
  EXPECT_GT(near_field->rows_b(), 0);
  EXPECT_FALSE(torch::equal(near->states, MustRun(ConfigForMode(SteeringMode::kBestOfN)).states));
}

TEST_F(SteeringTest, GuidanceNeverFiresOutsideTheWindow) {
  SteeringConfig c = ConfigForMode(SteeringMode::kCfg);
  c.gate_m = 100.f;  // every particle is "near F".
  c.window_lo = 5;
  c.window_hi = 9;
  auto field = Field();
  auto r = Run(c, field.get());
  ASSERT_TRUE(r.ok()) << r.status();
  for (int i = 0; i < c.num_steps; ++i) {
    EXPECT_EQ(r->diagnostics.guidance_fire_rate[i], (i >= 5 && i <= 9) ? 1.f : 0.f) << i;
  }
  EXPECT_EQ(field->rows_b(), 5 * c.num_particles);
  // The gated-only policy makes exactly one prompt-B call per fired step, all rows.
  int b_calls = 0;
  for (const auto& rows : field->b_rows_log()) {
    if (rows.empty()) continue;
    ++b_calls;
    EXPECT_EQ(static_cast<int>(rows.size()), c.num_particles);
  }
  EXPECT_EQ(b_calls, 5);
  EXPECT_EQ(r->diagnostics.model_calls, c.num_steps + 5);
}

TEST_F(SteeringTest, PromptBRunsOnlyForGatedRows) {
  auto field = Field();
  auto r = Run(ConfigForMode(SteeringMode::kCfg), field.get());
  ASSERT_TRUE(r.ok());
  // Recompute each step's gate from the recorded distances; prompt B saw exactly those rows.
  std::vector<std::vector<int64_t>> expected;
  for (const auto& d : r->diagnostics.forbidden_distance_m) {
    std::vector<int64_t> rows;
    for (size_t k = 0; k < d.size(); ++k) {
      if (d[k] < 0.05f) rows.push_back(static_cast<int64_t>(k));
    }
    if (!rows.empty()) expected.push_back(rows);
  }
  std::vector<std::vector<int64_t>> seen;
  for (const auto& rows : field->b_rows_log()) {
    if (!rows.empty()) seen.push_back(rows);
  }
  EXPECT_EQ(seen, expected);
  EXPECT_FALSE(expected.empty());
  int64_t total = 0;
  for (const auto& rows : expected) total += rows.size();
  EXPECT_LT(total, static_cast<int64_t>(25) * 16);  // the gate is selective in this scene.
}

TEST_F(SteeringTest, BatchedPromptBPassGivesTheSameResultInFewerCalls) {
  SamplerOptions batched;
  batched.b_pass = SamplerOptions::BPass::kWithA;
  const SteeringConfig c = ConfigForMode(SteeringMode::kFull);
  auto gated_field = Field();
  auto gated = Run(c, gated_field.get());
  auto one_field = Field();
  auto one = Run(c, one_field.get(), nullptr, batched);
  ASSERT_TRUE(gated.ok() && one.ok());
  EXPECT_TRUE(torch::allclose(gated->states, one->states, 1e-5, 1e-5));
  EXPECT_EQ(one->diagnostics.model_calls, c.num_steps);
  EXPECT_GT(gated->diagnostics.model_calls, c.num_steps);
  EXPECT_EQ(one->diagnostics.model_rows_b, c.num_steps * c.num_particles);
}

// ---------------------------------------------------------------------------------------------
// Several forbidden parts: Eq. 3 summed over one prompt B_k per part (Perp-Neg with several
// negatives), each term gated by its own part's region.

TEST_F(SteeringTest, SummedGuidanceWithOnePartIsApplyGatedGuidanceBitForBit) {
  at::Generator gen = MakeSteeringGenerator(3);
  const at::Tensor v_a = at::randn({6, kStateDim}, gen, torch::kFloat);
  const at::Tensor v_b_all = at::randn({6, kStateDim}, gen, torch::kFloat);
  const at::Tensor rows = torch::tensor({0, 3, 4}, torch::kLong);
  const at::Tensor v_b_rows = v_b_all.index_select(0, rows);
  const at::Tensor one = ApplyGatedGuidance(v_a, v_b_rows, rows, 1.5f);
  const at::Tensor summed = ApplySummedGatedGuidance(v_a, {v_b_rows}, {rows}, 1.5f);
  EXPECT_TRUE(torch::equal(one, summed));
  EXPECT_FALSE(torch::equal(one, v_a));  // the guidance did change something.
  // No gated row in any part: v^A unchanged.
  const at::Tensor none = torch::empty({0}, torch::kLong);
  EXPECT_TRUE(torch::equal(
      ApplySummedGatedGuidance(v_a, {torch::empty({0, kStateDim}), torch::empty({0, kStateDim})},
                               {none, none}, 1.5f),
      v_a));
}

TEST_F(SteeringTest, SummedGuidanceIsEquation3SummedOnAHandComputedCase) {
  // Three particles, v_c^A = e_0 each and pose channels 0.7. Part 1 gates rows {0, 1} with
  // v_c^{B_1} = e_1: orth(e_0 − e_1, e_0) = −e_1. Part 2 gates rows {0, 2} with v_c^{B_2} =
  // e_0 + 2 e_2: orth(−2 e_2, e_0) = −2 e_2. With w = 0.5: row 0 gets both terms (e_0 − 0.5 e_1 −
  // e_2), row 1 only part 1's (e_0 − 0.5 e_1), row 2 only part 2's (e_0 − e_2).
  at::Tensor v_a = torch::full({3, kStateDim}, 0.7f);
  v_a.narrow(1, kContactOffset, kContactDim).zero_();
  v_a.select(1, kContactOffset).fill_(1.f);
  at::Tensor v_b1 = torch::zeros({2, kStateDim});
  v_b1.select(1, kContactOffset + 1).fill_(1.f);
  at::Tensor v_b2 = torch::zeros({2, kStateDim});
  v_b2.select(1, kContactOffset).fill_(1.f);
  v_b2.select(1, kContactOffset + 2).fill_(2.f);
  const at::Tensor v = ApplySummedGatedGuidance(
      v_a, {v_b1, v_b2}, {torch::tensor({0, 1}, torch::kLong), torch::tensor({0, 2}, torch::kLong)},
      0.5f);
  at::Tensor expect = v_a.clone();
  expect[0][kContactOffset + 1].fill_(-0.5f);
  expect[0][kContactOffset + 2].fill_(-1.f);
  expect[1][kContactOffset + 1].fill_(-0.5f);
  expect[2][kContactOffset + 2].fill_(-1.f);
  EXPECT_TRUE(torch::equal(v, expect)) << v.narrow(1, kContactOffset, 3);
}

TEST_F(SteeringTest, OneNegativeRegionGivesTheSinglePromptResultBitForBit) {
  // negative_regions = {a tree of F's own points} runs the per-part code with K = 1: the same
  // particles, Φ_max, selection and prompt-B rows as the default (one B gated by F), in both
  // prompt-B passes.
  const PointKdTree same_region(Cap(SpherePoints(2000, kRadius)));
  for (const auto pass : {SamplerOptions::BPass::kGatedRowsOnly, SamplerOptions::BPass::kWithA}) {
    SteeringConfig c = ConfigForMode(SteeringMode::kFull);
    c.seed = 11;
    SamplerOptions plain, per_part;
    plain.b_pass = per_part.b_pass = pass;
    per_part.negative_regions = {&same_region};
    const SteeringResult a = MustRun(c, nullptr, plain);
    const SteeringResult b = MustRun(c, nullptr, per_part);
    EXPECT_TRUE(torch::equal(a.states, b.states));
    EXPECT_EQ(a.phi_max, b.phi_max);
    EXPECT_EQ(a.selected, b.selected);
    EXPECT_EQ(a.diagnostics.guidance_fire_rate, b.diagnostics.guidance_fire_rate);
    EXPECT_EQ(a.diagnostics.model_rows_b, b.diagnostics.model_rows_b);
    EXPECT_GT(a.diagnostics.model_rows_b, 0);
  }
}

TEST_F(SteeringTest, APartsTermFiresOnlyNearItsOwnPart) {
  // Part "cap" is where prompt A's contacts go; part "far" is 17 m away. Whichever order they
  // come in, the far part's prompt B is never evaluated and the particles are those of the cap
  // alone, bit for bit (F = cap ∪ far measures like the cap).
  std::vector<Eigen::Vector3f> both = Cap(SpherePoints(2000, kRadius));
  both.emplace_back(10.f, 10.f, 10.f);
  const PointKdTree union_f(both);
  GaussianTarget other = target_b_;
  for (float& m : other.mean) m = -m;
  const SteeringConfig c = ConfigForMode(SteeringMode::kCfg);
  auto alone_field = Field();
  auto alone = Run(c, alone_field.get());
  ASSERT_TRUE(alone.ok()) << alone.status();
  ASSERT_GT(alone_field->rows_b(), 0);
  for (int cap_index : {0, 1}) {
    auto field = *GaussianFlowField::Create(
        target_a_, cap_index == 0 ? std::vector<GaussianTarget>{target_b_, other}
                                  : std::vector<GaussianTarget>{other, target_b_});
    SamplerOptions options;
    options.negative_regions = cap_index == 0
                                   ? std::vector<const PointKdTree*>{&forbidden_, &far_forbidden_}
                                   : std::vector<const PointKdTree*>{&far_forbidden_, &forbidden_};
    auto r = RunSteeredSampler(*field, c, codec_, union_f, object_,
                               MakeContactProxyGeometryFn(union_f, object_), options);
    ASSERT_TRUE(r.ok()) << r.status();
    for (const auto& rows : field->b_rows_log(1 - cap_index)) EXPECT_TRUE(rows.empty());
    std::vector<std::vector<int64_t>> cap_rows, alone_rows;
    for (const auto& rows : field->b_rows_log(cap_index)) {
      if (!rows.empty()) cap_rows.push_back(rows);
    }
    for (const auto& rows : alone_field->b_rows_log()) {
      if (!rows.empty()) alone_rows.push_back(rows);
    }
    EXPECT_EQ(cap_rows, alone_rows) << "cap at " << cap_index;
    EXPECT_TRUE(torch::equal(r->states, alone->states)) << "cap at " << cap_index;
    EXPECT_EQ(r->diagnostics.model_rows_b, alone->diagnostics.model_rows_b);
  }
}

TEST_F(SteeringTest, EachPartsPromptBRunsExactlyWhereItsOwnGateFires) {
  // The cap split into two halves (x >= 0, x < 0), one prompt B each: at every step the rows
  // evaluated under B_k are the particles whose look-ahead contacts lie within the gate of half
  // k, recomputed here from the recorded look-ahead, and both terms change the result.
  std::vector<Eigen::Vector3f> east, west;
  for (const Eigen::Vector3f& p : Cap(SpherePoints(2000, kRadius))) {
    (p.x() >= 0.f ? east : west).push_back(p);
  }
  const PointKdTree east_tree(east), west_tree(west);
  GaussianTarget west_b = target_b_;
  for (int s = 0; s < kNumContactSlots; ++s)
    west_b.mean[kContactOffset + s * kContactSlotDim] *= -1.f;
  SteeringConfig c = ConfigForMode(SteeringMode::kCfg);
  c.seed = 5;
  SamplerOptions options;
  options.record_lookahead = true;
  options.negative_regions = {&east_tree, &west_tree};
  auto field =
      *GaussianFlowField::Create(target_a_, std::vector<GaussianTarget>{target_b_, west_b});
  auto r = Run(c, field.get(), &forbidden_, options);
  ASSERT_TRUE(r.ok()) << r.status();

  const StateCodec identity;  // the recorded look-ahead is in metres already.
  std::vector<std::vector<int64_t>> expected[2], seen[2];
  int64_t expected_rows = 0;
  for (int i = 0; i < c.num_steps; ++i) {
    if (!InGuidanceWindow(c, i)) continue;
    std::vector<int64_t> rows[2];
    for (int k = 0; k < 2; ++k) {
      const std::vector<float> d = ContactSetDistance(r->diagnostics.lookahead_contacts[i],
                                                      identity, k == 0 ? east_tree : west_tree);
      for (int j = 0; j < c.num_particles; ++j) {
        if (d[j] < c.gate_m) rows[k].push_back(j);
      }
      expected_rows += static_cast<int64_t>(rows[k].size());
    }
    if (rows[0].empty() && rows[1].empty()) continue;  // no prompt-B call at this step.
    for (int k = 0; k < 2; ++k) expected[k].push_back(rows[k]);
  }
  const int calls = field->calls();
  for (int call = 0; call < calls; ++call) {
    if (field->b_rows_log(0)[call].empty() && field->b_rows_log(1)[call].empty()) continue;
    for (int k = 0; k < 2; ++k) seen[k].push_back(field->b_rows_log(k)[call]);
  }
  for (int k = 0; k < 2; ++k) EXPECT_EQ(seen[k], expected[k]) << "part " << k;
  EXPECT_EQ(r->diagnostics.model_rows_b, expected_rows);
  int64_t east_fired = 0, west_fired = 0;
  for (int k = 0; k < 2; ++k) {
    for (const auto& rows : expected[k]) (k == 0 ? east_fired : west_fired) += rows.size();
  }
  EXPECT_GT(east_fired, 0);
  EXPECT_GT(west_fired, 0);

  // With prompt B in A's pass every part's B runs on every row inside the window, and the
  // result is the gated-only one.
  SamplerOptions with_a = options;
  with_a.b_pass = SamplerOptions::BPass::kWithA;
  auto batched_field =
      *GaussianFlowField::Create(target_a_, std::vector<GaussianTarget>{target_b_, west_b});
  auto batched = Run(c, batched_field.get(), &forbidden_, with_a);
  ASSERT_TRUE(batched.ok()) << batched.status();
  EXPECT_TRUE(torch::allclose(batched->states, r->states, 1e-5, 1e-5));
  EXPECT_EQ(batched->diagnostics.model_calls, c.num_steps);
  EXPECT_EQ(batched->diagnostics.model_rows_b,
            2 * (c.window_hi - c.window_lo + 1) * c.num_particles);

  // Dropping either part's term changes the particles: both terms act.
  for (int k = 0; k < 2; ++k) {
    SamplerOptions one = options;
    one.record_lookahead = false;
    one.negative_regions = {k == 0 ? &east_tree : &west_tree};
    auto single = *GaussianFlowField::Create(target_a_, k == 0 ? target_b_ : west_b);
    auto s = Run(c, single.get(), &forbidden_, one);
    ASSERT_TRUE(s.ok()) << s.status();
    EXPECT_FALSE(torch::equal(s->states, r->states)) << "only part " << k;
  }
}

TEST_F(SteeringTest, GuidancePushesContactsAwayFromForbiddenRegion) {
  // Averaged over seeds: CFG's final contacts end farther from F than best-of-N's.
  double bon_sum = 0, cfg_sum = 0;
  for (uint64_t seed = 0; seed < 4; ++seed) {
    SteeringConfig bon = ConfigForMode(SteeringMode::kBestOfN),
                   cfg = ConfigForMode(SteeringMode::kCfg);
    bon.seed = cfg.seed = seed;
    for (const ParticleGeometry& g : MustRun(bon).diagnostics.final_geometry)
      bon_sum += g.clearance_m;
    for (const ParticleGeometry& g : MustRun(cfg).diagnostics.final_geometry)
      cfg_sum += g.clearance_m;
  }
  EXPECT_GT(cfg_sum, bon_sum * 1.05);
}

// ---------------------------------------------------------------------------------------------
// Eq. 4-5 and resampling.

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

// ---------------------------------------------------------------------------------------------
// The whole sampler.

TEST_F(SteeringTest, SelectionAndOutputsAreConsistent) {
  const SteeringResult r = MustRun(ConfigForMode(SteeringMode::kFull));
  ASSERT_EQ(r.states.sizes(), (std::vector<int64_t>{16, kStateDim}));
  EXPECT_TRUE(torch::allclose(r.states_denormalised, DenormaliseStates(r.states, codec_)));
  auto again = SelectBest(r.diagnostics.final_geometry, 0.01f, 3);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(r.selected, again->index);
  EXPECT_EQ(r.diagnostics.unique_particles.size(), 25u);
  EXPECT_EQ(r.diagnostics.phi.size(), 25u);
  EXPECT_EQ(r.diagnostics.model_rows_a, 25 * 16);
  const StageTimings& t = r.diagnostics.timings;
  EXPECT_GT(t.total_s, 0.0);
  EXPECT_GE(t.total_s, t.model_s + t.guidance_s + t.distances_s + t.resampling_s + t.integration_s +
                           t.selection_s - 1e-6);
}

TEST_F(SteeringTest, SingleModeRunsOneParticle) {
  auto field = Field();
  auto r = Run(ConfigForMode(SteeringMode::kSingle), field.get());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->states.size(0), 1);
  EXPECT_EQ(r->selected, 0);
  EXPECT_EQ(field->rows_b(), 0);
  EXPECT_TRUE(r->diagnostics.resampling.empty());
}

TEST_F(SteeringTest, SameSeedSameResultDifferentSeedDifferent) {
  SteeringConfig c = ConfigForMode(SteeringMode::kFull);
  c.seed = 42;
  const SteeringResult a = MustRun(c), b = MustRun(c);
  EXPECT_TRUE(torch::equal(a.states, b.states));
  EXPECT_EQ(a.phi_max, b.phi_max);
  EXPECT_EQ(a.selected, b.selected);
  ASSERT_EQ(a.diagnostics.resampling.size(), b.diagnostics.resampling.size());
  for (size_t j = 0; j < a.diagnostics.resampling.size(); ++j) {
    EXPECT_EQ(a.diagnostics.resampling[j].ancestors, b.diagnostics.resampling[j].ancestors);
  }
  c.seed = 43;
  EXPECT_FALSE(torch::equal(MustRun(c).states, a.states));
}

// Recording the look-ahead only reads: the same seed gives the same particles, Φ_max and
// selection bit for bit, and each recorded step is x̂_c in metres, consistent with the distances
// to F the step used.
TEST_F(SteeringTest, RecordingTheLookaheadChangesNothingAndMatchesTheDistances) {
  SteeringConfig c = ConfigForMode(SteeringMode::kFull);
  c.seed = 7;
  SamplerOptions recording;
  recording.record_lookahead = true;
  const SteeringResult plain = MustRun(c);
  const SteeringResult recorded = MustRun(c, nullptr, recording);
  EXPECT_TRUE(plain.diagnostics.lookahead_contacts.empty());
  EXPECT_TRUE(torch::equal(plain.states, recorded.states));
  EXPECT_EQ(plain.phi_max, recorded.phi_max);
  EXPECT_EQ(plain.selected, recorded.selected);
  EXPECT_EQ(plain.diagnostics.phi, recorded.diagnostics.phi);

  const auto& steps = recorded.diagnostics.lookahead_contacts;
  ASSERT_EQ(static_cast<int>(steps.size()), c.num_steps);
  const StateCodec identity;
  for (int i = 0; i < c.num_steps; ++i) {
    ASSERT_EQ(steps[i].size(0), c.num_particles);
    ASSERT_EQ(steps[i].size(1), kContactDim);
    // Metres: the distances of de-normalised contacts under the identity codec are the step's.
    const std::vector<float> d = ContactSetDistance(steps[i], identity, forbidden_);
    const std::vector<float>& used = recorded.diagnostics.forbidden_distance_m[i];
    for (int k = 0; k < c.num_particles; ++k) {
      if (std::isinf(used[k])) {
        EXPECT_TRUE(std::isinf(d[k])) << "step " << i << " particle " << k;
      } else {
        EXPECT_NEAR(d[k], used[k], 1e-5f) << "step " << i << " particle " << k;
      }
    }
  }
  // The look-ahead moves: the first step's contacts are not the last step's.
  EXPECT_FALSE(torch::allclose(steps.front(), steps.back()));
}

class BadShapeField : public VelocityField {
 public:
  absl::StatusOr<VelocityBatch> Velocity(const at::Tensor& x, float, const at::Tensor& rows_a,
                                         const std::vector<at::Tensor>&) override {
    return VelocityBatch{torch::zeros({rows_a.numel(), 59}), {}};
  }
};

TEST_F(SteeringTest, ErrorsAreStatuses) {
  auto field = Field();
  SteeringConfig bad = ConfigForMode(SteeringMode::kFull);
  bad.num_particles = 0;
  auto r = Run(bad, field.get());
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(r.status().message()), ::testing::HasSubstr("num_particles"));

  BadShapeField bad_field;
  auto shape = Run(ConfigForMode(SteeringMode::kFull), &bad_field);
  EXPECT_EQ(shape.status().code(), absl::StatusCode::kInternal);
  EXPECT_THAT(std::string(shape.status().message()), ::testing::HasSubstr("[16, 60]"));

  SamplerOptions deadline;
  deadline.before_step = [](int step) {
    return step == 3 ? absl::DeadlineExceededError("deadline") : absl::OkStatus();
  };
  auto late = Run(ConfigForMode(SteeringMode::kFull), field.get(), nullptr, deadline);
  EXPECT_EQ(late.status().code(), absl::StatusCode::kDeadlineExceeded);

  auto no_fn = RunSteeredSampler(*field, SteeringConfig(), codec_, forbidden_, object_, nullptr);
  EXPECT_EQ(no_fn.status().code(), absl::StatusCode::kInvalidArgument);
  auto short_fn =
      RunSteeredSampler(*field, SteeringConfig(), codec_, forbidden_, object_,
                        [](const at::Tensor&) -> absl::StatusOr<std::vector<ParticleGeometry>> {
                          return std::vector<ParticleGeometry>(3);
                        });
  EXPECT_EQ(short_fn.status().code(), absl::StatusCode::kInternal);
}

}  // namespace
}  // namespace negrasp::steering
