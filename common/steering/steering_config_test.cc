// Tests of the torch-free parts of steering: config validation and modes, the state codec, and
// the final selection of Algorithm 1.
#include "common/steering/steering_config.h"

#include <cmath>
#include <limits>
#include <random>

#include "common/scores/scores.h"
#include "common/steering/final_selection.h"
#include "common/steering/state_codec.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::steering {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::string Message(const absl::Status& s) { return std::string(s.message()); }

TEST(SteeringConfigTest, DefaultsAreThePapersAndValid) {
  const SteeringConfig c;
  EXPECT_EQ(c.num_particles, 16);
  EXPECT_EQ(c.num_steps, 25);
  EXPECT_FLOAT_EQ(c.guidance_weight, 4.f);
  EXPECT_FLOAT_EQ(c.gate_m, 0.05f);
  EXPECT_EQ(c.window_lo, 0);
  EXPECT_EQ(c.window_hi, 24);
  EXPECT_EQ(c.resample_steps, (std::vector<int>{10, 20}));
  EXPECT_FLOAT_EQ(c.lambda, 20.f);
  EXPECT_FLOAT_EQ(c.churn_eta, 0.1f);
  EXPECT_FLOAT_EQ(c.tau_m, 0.02f);
  EXPECT_FLOAT_EQ(c.delta_m, 0.03f);
  EXPECT_FLOAT_EQ(c.margin_m, 0.01f);
  EXPECT_TRUE(ValidateSteeringConfig(c).ok());
}

TEST(SteeringConfigTest, ModesOnlySetKnobs) {
  SteeringConfig base;
  base.churn_eta = 0.2f;
  base.guidance_weight = 6.f;
  const SteeringConfig single = ConfigForMode(SteeringMode::kSingle, base);
  EXPECT_EQ(single.num_particles, 1);
  EXPECT_FALSE(single.enable_guidance);
  EXPECT_FALSE(single.enable_resampling);
  EXPECT_EQ(single.churn_eta, 0.f);

  const SteeringConfig bon = ConfigForMode(SteeringMode::kBestOfN, base);
  EXPECT_EQ(bon.num_particles, 16);
  EXPECT_FALSE(bon.enable_guidance);
  EXPECT_FALSE(bon.enable_resampling);
  EXPECT_EQ(bon.churn_eta, 0.f);

  const SteeringConfig cfg = ConfigForMode(SteeringMode::kCfg, base);
  EXPECT_TRUE(cfg.enable_guidance);
  EXPECT_FALSE(cfg.enable_resampling);
  EXPECT_EQ(cfg.churn_eta, 0.f);
  EXPECT_EQ(cfg.guidance_weight, 6.f);

  const SteeringConfig smc = ConfigForMode(SteeringMode::kSmc, base);
  EXPECT_TRUE(smc.enable_guidance);
  EXPECT_TRUE(smc.enable_resampling);
  EXPECT_EQ(smc.churn_eta, 0.f);

  const SteeringConfig full = ConfigForMode(SteeringMode::kFull, base);
  EXPECT_TRUE(full.enable_guidance);
  EXPECT_TRUE(full.enable_resampling);
  EXPECT_EQ(full.churn_eta, 0.2f);
  for (SteeringMode m : {SteeringMode::kSingle, SteeringMode::kBestOfN, SteeringMode::kCfg,
                         SteeringMode::kSmc, SteeringMode::kFull}) {
    EXPECT_TRUE(ValidateSteeringConfig(ConfigForMode(m)).ok()) << SteeringModeName(m);
  }
}

TEST(SteeringConfigTest, ModeNamesRoundTrip) {
  for (SteeringMode m : {SteeringMode::kSingle, SteeringMode::kBestOfN, SteeringMode::kCfg,
                         SteeringMode::kSmc, SteeringMode::kFull}) {
    auto parsed = ParseSteeringMode(SteeringModeName(m));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, m);
  }
  auto bad = ParseSteeringMode("turbo");
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(bad.status().message()), HasSubstr("\"turbo\""));
}

// Each mutation must be rejected with a message that names the field.
struct BadConfigCase {
  const char* field;
  void (*mutate)(SteeringConfig&);
};

TEST(SteeringConfigTest, ValidationNamesTheField) {
  const BadConfigCase cases[] = {
      {"num_particles", [](SteeringConfig& c) { c.num_particles = 0; }},
      {"num_particles", [](SteeringConfig& c) { c.num_particles = kMaxParticles + 1; }},
      {"num_steps", [](SteeringConfig& c) { c.num_steps = 0; }},
      {"num_steps", [](SteeringConfig& c) { c.num_steps = kMaxSteps + 1; }},
      {"guidance_weight", [](SteeringConfig& c) { c.guidance_weight = -1.f; }},
      {"guidance_weight", [](SteeringConfig& c) { c.guidance_weight = kNaN; }},
      {"guidance_weight", [](SteeringConfig& c) { c.guidance_weight = 3.4e38f; }},
      {"gate_m", [](SteeringConfig& c) { c.gate_m = -0.01f; }},
      {"window_lo", [](SteeringConfig& c) { c.window_lo = -1; }},
      {"window_hi", [](SteeringConfig& c) { c.window_hi = 25; }},
      {"window_hi", [](SteeringConfig& c) { c.window_lo = 10, c.window_hi = 5; }},
      {"window_hi", [](SteeringConfig& c) { c.num_steps = 10; }},  // default hi 24 > 9.
      {"resample_steps[1]",
       [](SteeringConfig& c) {
         c.resample_steps = {10, 25};
       }},
      {"resample_steps[0]", [](SteeringConfig& c) { c.resample_steps = {-1}; }},
      {"resample_steps[1]",
       [](SteeringConfig& c) {
         c.resample_steps = {10, 10};
       }},
      {"lambda", [](SteeringConfig& c) { c.lambda = -20.f; }},
      {"tau_m", [](SteeringConfig& c) { c.tau_m = 0.f; }},
      {"delta_m", [](SteeringConfig& c) { c.delta_m = kInf; }},
      {"churn_eta", [](SteeringConfig& c) { c.churn_eta = -0.1f; }},
      {"churn_eta", [](SteeringConfig& c) { c.churn_eta = kMaxChurnEta * 2; }},
      {"margin_m", [](SteeringConfig& c) { c.margin_m = -0.001f; }},
      {"margin_relaxations", [](SteeringConfig& c) { c.margin_relaxations = -1; }},
  };
  for (const BadConfigCase& bad : cases) {
    SteeringConfig c;
    bad.mutate(c);
    const absl::Status s = ValidateSteeringConfig(c);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << bad.field;
    EXPECT_THAT(std::string(s.message()),
                StartsWith(std::string("SteeringConfig.") + bad.field + " "))
        << s.message();
  }
}

TEST(SteeringConfigTest, ValidationMessageStatesRangeAndValue) {
  SteeringConfig c;
  c.num_particles = 300;
  EXPECT_EQ(ValidateSteeringConfig(c).message(),
            "SteeringConfig.num_particles must be in [1, 256], got 300");
  c = SteeringConfig();
  c.num_steps = 10;
  EXPECT_EQ(ValidateSteeringConfig(c).message(),
            "SteeringConfig.window_hi must be in [window_lo = 0, num_steps - 1 = 9], got 24");
}

TEST(SteeringConfigTest, LimitsAreInclusive) {
  SteeringConfig c;
  c.num_particles = kMaxParticles;
  c.num_steps = kMaxSteps;
  c.window_hi = kMaxSteps - 1;
  c.resample_steps = {0, kMaxSteps - 1};
  EXPECT_TRUE(ValidateSteeringConfig(c).ok());
  c.resample_steps.clear();
  EXPECT_TRUE(ValidateSteeringConfig(c).ok());
}

TEST(StateCodecTest, IdentityByDefaultAndRoundTrip) {
  StateCodec id;
  EXPECT_TRUE(id.is_identity());
  EXPECT_EQ(id.Denormalise(40, 0.25f), 0.25f);

  std::vector<float> mean(kStateDim, 0.f), std(kStateDim, 1.f);
  mean[kContactOffset] = 0.1f;
  std[kContactOffset] = 0.05f;
  auto codec = StateCodec::Create(mean, std);
  ASSERT_TRUE(codec.ok());
  EXPECT_FALSE(codec->is_identity());
  EXPECT_FLOAT_EQ(codec->Denormalise(kContactOffset, 2.f), 0.2f);
  EXPECT_FLOAT_EQ(codec->Normalise(kContactOffset, 0.2f), 2.f);
}

TEST(StateCodecTest, RejectsBadStatistics) {
  std::vector<float> mean(kStateDim, 0.f), std(kStateDim, 1.f);
  EXPECT_THAT(Message(StateCodec::Create(std::vector<float>(59, 0.f), std).status()),
              HasSubstr("StateCodec.mean must have 60 entries"));
  std[7] = 0.f;
  EXPECT_THAT(Message(StateCodec::Create(mean, std).status()), HasSubstr("StateCodec.std[7]"));
  std[7] = 1.f;
  mean[3] = kNaN;
  EXPECT_THAT(Message(StateCodec::Create(mean, std).status()), HasSubstr("StateCodec.mean[3]"));
}

// ---------------------------------------------------------------------------------------------
// Final selection (paper Sec. 3.4).

TEST(SelectBestTest, PrefersCompliantOverCloser) {
  // Candidate 0 hugs the object but touches F; 2 is compliant and closer than 1.
  const std::vector<ParticleGeometry> g = {
      {/*clearance_m=*/0.000f, /*object_distance_m=*/0.001f},
      {0.020f, 0.010f},
      {0.015f, 0.004f},
      {0.009f, 0.002f},  // just under the 10 mm margin.
  };
  auto s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 2);
  EXPECT_EQ(s->rule, SelectionRule::kMargin);
  EXPECT_FLOAT_EQ(s->margin_used_m, 0.01f);
  EXPECT_EQ(s->num_qualified, 2);
}

TEST(SelectBestTest, RelaxedRungsDownToTheViolationThresholdPreferTheObject) {
  // Nobody reaches 10 mm or 5 mm; two are compliant (>= τ_v = 4 mm): the closer of those wins
  // at the τ_v rung, although a violating one is closer still.
  const std::vector<ParticleGeometry> g = {
      {0.0045f, 0.006f},
      {0.0042f, 0.002f},
      {0.0039f, 0.000f},
  };
  auto s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 1);
  EXPECT_EQ(s->rule, SelectionRule::kRelaxedMargin);
  EXPECT_FLOAT_EQ(s->margin_used_m, scores::kContactThresholdM);
  EXPECT_EQ(s->num_qualified, 2);
}

TEST(SelectBestTest, BelowTheViolationThresholdTheLargestClearanceWins) {
  // Everybody violates the metric. At the 2.5 mm rung candidates 0 and 1 qualify; the old rule
  // took 1 (closer to the object), the paper's least-violating reading takes 0.
  const std::vector<ParticleGeometry> g = {
      {0.0030f, 0.008f},
      {0.0026f, 0.001f},
      {0.0010f, 0.000f},
      {-0.002f, 0.000f},
  };
  auto s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 0);
  EXPECT_EQ(s->rule, SelectionRule::kRelaxedClearance);
  EXPECT_FLOAT_EQ(s->margin_used_m, 0.0025f);
  EXPECT_EQ(s->num_qualified, 2);
}

TEST(SelectBestTest, LadderRungsInOrder) {
  // Equal object distances, one candidate per rung of m = 10 mm, K = 3:
  // 10, 5, τ_v = 4, 2.5, 1.25, 0, then the least-violating fallback.
  const std::vector<ParticleGeometry> g = {{-0.001f, 0.01f}, {0.0005f, 0.01f}, {0.0015f, 0.01f},
                                           {0.003f, 0.01f},  {0.0045f, 0.01f}, {0.007f, 0.01f},
                                           {0.012f, 0.01f}};
  auto order = RankCandidates(g, 0.01f, 3, 7);
  ASSERT_TRUE(order.ok());
  const std::vector<int> expected_index = {6, 5, 4, 3, 2, 1, 0};
  const std::vector<float> expected_rung = {0.01f,   0.005f,   scores::kContactThresholdM,
                                            0.0025f, 0.00125f, 0.f};
  const std::vector<SelectionRule> expected_rule = {
      SelectionRule::kMargin,           SelectionRule::kRelaxedMargin,
      SelectionRule::kRelaxedMargin,    SelectionRule::kRelaxedClearance,
      SelectionRule::kRelaxedClearance, SelectionRule::kRelaxedClearance,
      SelectionRule::kLeastViolating};
  for (size_t i = 0; i < order->size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ((*order)[i].index, expected_index[i]);
    EXPECT_EQ((*order)[i].rule, expected_rule[i]);
    if (i < expected_rung.size()) {
      EXPECT_FLOAT_EQ((*order)[i].margin_used_m, expected_rung[i]);
    }
  }
  EXPECT_TRUE(std::isnan(order->back().margin_used_m));
  EXPECT_EQ(SelectionRuleName(SelectionRule::kRelaxedClearance), "relaxed_clearance");
}

TEST(SelectBestTest, AViolatingCandidateNeverWinsOverACompliantOne) {
  // The case the old rule got wrong: the compliant candidate is neither executable nor close;
  // the violating one is both.
  std::vector<ParticleGeometry> g = {{0.0045f, 0.030f}, {0.003f, 0.000f}};
  g[0].executable = false;
  auto s = SelectBest(g, kDefaultSelectionMargin_m, SteeringConfig().margin_relaxations);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 0);
  // And over random populations at the default margin: the pick is compliant whenever anybody
  // is, and no violating candidate precedes a compliant one in RankCandidates' order.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> clearance(-0.004f, 0.012f), distance(0.f, 0.03f);
  std::bernoulli_distribution executable(0.5);
  std::uniform_int_distribution<int> links(-1, 12);
  const SteeringConfig config;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<ParticleGeometry> population(1 + trial % 16);
    for (ParticleGeometry& p : population) {
      p = {clearance(rng), distance(rng)};
      p.executable = executable(rng);
      p.contact_links = links(rng);
    }
    auto order = RankCandidates(population, config.margin_m, config.margin_relaxations,
                                static_cast<int>(population.size()));
    ASSERT_TRUE(order.ok());
    bool seen_violating = false;
    for (const Selection& pick : *order) {
      const bool compliant = population[pick.index].clearance_m >= scores::kContactThresholdM;
      ASSERT_FALSE(compliant && seen_violating) << "trial " << trial;
      seen_violating = seen_violating || !compliant;
    }
  }
}

TEST(SelectBestTest, MarginZeroAdmitsTouchingButNotPenetrating) {
  const std::vector<ParticleGeometry> g = {{-0.001f, 0.0f}, {0.0f, 0.02f}};
  auto s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 1);
  EXPECT_EQ(s->rule, SelectionRule::kRelaxedClearance);
  EXPECT_EQ(s->margin_used_m, 0.f);
}

TEST(SelectBestTest, FallsBackToLeastViolating) {
  // Signed clearances: every candidate penetrates F, so no rung (0 included) admits anyone and
  // the fallback is reached; the shallowest penetration wins, NaN ranks last.
  const std::vector<ParticleGeometry> g = {
      {-0.010f, 0.000f}, {-0.002f, 0.030f}, {kNaN, 0.0f}, {-0.005f, 0.001f}};
  auto s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 1);
  EXPECT_EQ(s->rule, SelectionRule::kLeastViolating);
  EXPECT_TRUE(std::isnan(s->margin_used_m));
  EXPECT_EQ(s->num_qualified, 0);
  // Nothing measured at all: the first, still as the fallback.
  auto nan = SelectBest({{kNaN, 0.f}, {kNaN, 0.f}}, 0.01f, 3);
  ASSERT_TRUE(nan.ok());
  EXPECT_EQ(nan->index, 0);
  EXPECT_EQ(nan->rule, SelectionRule::kLeastViolating);
}

TEST(SelectBestTest, AMarginUnderTheThresholdIsTakenAsGiven) {
  // m = 2 mm < τ_v: the first rung keeps the paper's rule (closest to the object) with the
  // caller's margin; only the relaxed rungs switch to the largest clearance.
  const std::vector<ParticleGeometry> g = {{0.006f, 0.010f}, {0.0025f, 0.001f}};
  auto s = SelectBest(g, 0.002f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 1);
  EXPECT_EQ(s->rule, SelectionRule::kMargin);
}

TEST(SelectBestTest, TiesAndNaNDistances) {
  // Equal object distance: the larger clearance wins. NaN object distance ranks last.
  const std::vector<ParticleGeometry> g = {{0.02f, kNaN}, {0.02f, 0.01f}, {0.03f, 0.01f}};
  auto s = SelectBest(g, 0.01f, 0);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 2);
  // Empty F (clearance +inf) qualifies at any margin.
  auto inf = SelectBest({{kInf, 0.5f}, {kInf, 0.1f}}, 0.01f, 0);
  ASSERT_TRUE(inf.ok());
  EXPECT_EQ(inf->index, 1);
}

TEST(SelectBestTest, ExecutableWinsAtTheSameMarginButNeverOverCompliance) {
  // 0 is closest but not executable; 1 is executable; 2 is executable and closest of all but
  // inside the margin, so it may not win while 0 and 1 are clear of F.
  std::vector<ParticleGeometry> g = {{0.02f, 0.001f}, {0.02f, 0.005f}, {0.001f, 0.0f}};
  g[0].executable = false;
  auto s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 1);
  EXPECT_EQ(s->num_qualified, 2);
  // No executable candidate clear of F: the closest of the compliant ones.
  g[1].executable = false;
  s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 0);
}

TEST(SelectBestTest, MoreLinksInContactWinAmongExecutableButNeverOverCompliance) {
  // 0 is the closest; 1 touches with more links; 2 touches with the most but is inside the
  // margin; 3 has the most links of the clear ones but is not executable.
  std::vector<ParticleGeometry> g = {
      {0.02f, 0.001f}, {0.02f, 0.004f}, {0.008f, 0.002f}, {0.02f, 0.003f}};
  g[0].contact_links = 4;
  g[1].contact_links = 7;
  g[2].contact_links = 11;
  g[3].contact_links = 12;
  g[3].executable = false;
  auto s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 1);
  // Equal counts: the closer one, as before.
  g[0].contact_links = 7;
  s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 0);
  // An unmeasured count (-1, an unrefined particle) compares by distance alone.
  g[0].contact_links = -1;
  s = SelectBest(g, 0.01f, 3);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->index, 0);
}

TEST(RankCandidatesTest, OrdersAsRepeatedSelection) {
  const std::vector<ParticleGeometry> g = {
      {0.000f, 0.001f}, {0.020f, 0.010f}, {0.015f, 0.004f}, {0.009f, 0.002f}};
  auto indices = [](const std::vector<Selection>& order) {
    std::vector<int> out;
    for (const Selection& s : order) out.push_back(s.index);
    return out;
  };
  auto order = RankCandidates(g, 0.01f, 3, 3);
  ASSERT_TRUE(order.ok());
  // 2 then 1 clear the margin; then 3 at the relaxed 5 mm.
  EXPECT_EQ(indices(*order), (std::vector<int>{2, 1, 3}));
  EXPECT_FLOAT_EQ((*order)[0].margin_used_m, 0.01f);
  EXPECT_FLOAT_EQ((*order)[2].margin_used_m, 0.005f);
  EXPECT_EQ((*order)[2].rule, SelectionRule::kRelaxedMargin);
  auto all = RankCandidates(g, 0.01f, 3, 10);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(indices(*all), (std::vector<int>{2, 1, 3, 0}));
  EXPECT_EQ(RankCandidates(g, 0.01f, 3, 0).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(SelectBestTest, RejectsBadArguments) {
  EXPECT_EQ(SelectBest({}, 0.01f, 3).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SelectBest({{0.f, 0.f}}, -1.f, 3).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SelectBest({{0.f, 0.f}}, 0.01f, 17).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace negrasp::steering
