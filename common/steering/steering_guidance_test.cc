// Algorithm 1 against the closed-form flow (steering_test_fixture.h): the look-ahead, the gate
// and Perp-Neg guidance (Eq. 2-3), with one forbidden part and with several.
#include <torch/torch.h>

#include <cmath>
#include <vector>

#include "common/steering/steering_test_fixture.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::steering {
namespace {

using geometry::PointKdTree;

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

}  // namespace
}  // namespace negrasp::steering
