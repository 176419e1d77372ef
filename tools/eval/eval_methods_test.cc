// Method strings to steering configs and prediction file names.
#include "tools/eval/eval_methods.h"

#include <gtest/gtest.h>

#include "tools/eval/eval_tables.h"

namespace negrasp::eval {
namespace {

TEST(MethodConfigTest, ModeAndKnobsInTheirUnits) {
  absl::StatusOr<v1::SteeringConfig> c = MethodConfig("full@N=32;margin=5;R=5+15;refine=off");
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_EQ(c->mode(), v1::STEERING_MODE_FULL);
  EXPECT_EQ(c->num_particles(), 32);
  EXPECT_TRUE(c->margin_set());
  EXPECT_FLOAT_EQ(c->margin_m(), 0.005f);  // the knob is in mm
  EXPECT_TRUE(c->resample_set());
  ASSERT_EQ(c->resample_steps_size(), 2);
  EXPECT_EQ(c->resample_steps(1), 15);
  EXPECT_EQ(c->refine().mode(), v1::REFINE_MODE_OFF);
  EXPECT_EQ(MethodConfig("bon")->mode(), v1::STEERING_MODE_BON);
  EXPECT_EQ(MethodConfig("full@resampling=systematic")->resampling(),
            v1::RESAMPLING_SCHEME_SYSTEMATIC);
  EXPECT_EQ(MethodConfig("bon")->resampling(), v1::RESAMPLING_SCHEME_UNSPECIFIED);
}

TEST(MethodConfigTest, RefusesUnknownModesAndMalformedKnobs) {
  EXPECT_EQ(MethodConfig("best").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MethodConfig("full@Q=1").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MethodConfig("full@N").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MethodConfig("full@window=3").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MethodConfig("full@refine=maybe").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(MethodConfig("full@resampling=stratified").status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(MethodConfigTest, EverySweepParses) {
  ASSERT_FALSE(SweepMethods().empty());
  for (const std::string& method : SweepMethods()) {
    EXPECT_TRUE(MethodConfig(method).ok()) << method;
  }
}

TEST(MethodConfigTest, NoResamplingAndChurnWithoutSteering) {
  absl::StatusOr<v1::SteeringConfig> none = MethodConfig("full@R=none");
  ASSERT_TRUE(none.ok()) << none.status();
  EXPECT_TRUE(none->resample_set());
  EXPECT_EQ(none->resample_steps_size(), 0);
  absl::StatusOr<v1::SteeringConfig> churn = MethodConfig("bon@eta=0.05");
  ASSERT_TRUE(churn.ok()) << churn.status();
  EXPECT_EQ(churn->mode(), v1::STEERING_MODE_BON);
  EXPECT_TRUE(churn->churn_eta_set());
  EXPECT_FLOAT_EQ(churn->churn_eta(), 0.05f);
}

TEST(PredictionFileTest, SeedOneHasNoSuffixAndKnobsBecomeUnderscores) {
  EXPECT_EQ(PredictionFile("out", "full@R=5+15", 1), "out/predictions/full_R_5_15.jsonl");
  EXPECT_EQ(PredictionFile("out", "bon", 3), "out/predictions/bon.seed3.jsonl");
}

}  // namespace
}  // namespace negrasp::eval
