// Algorithm 1 against the closed-form flow (steering_test_fixture.h): the whole sampler, its
// selection, seeding, recording and errors.
#include <torch/torch.h>

#include <string>
#include <vector>

#include "common/steering/steering_test_fixture.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace negrasp::steering {
namespace {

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
