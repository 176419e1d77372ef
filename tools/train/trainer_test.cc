#include "tools/train/trainer.h"

#include <torch/torch.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "common/model/modules.h"
#include "gtest/gtest.h"
#include "tools/train/synthetic_dataset.h"

namespace negrasp::train {
namespace {

using model::kStateDim;

dataset::Dataset MakeDataset(int num_objects) { return MakeSyntheticDataset(num_objects, 1); }

model::ModelConfig TinyModel() { return *model::ModelConfig::Preset("tiny"); }
model::TrainConfig TinyTrain() {
  auto c = *model::TrainConfig::Preset("tiny");
  c.log_every = 0;
  c.val_every = 0;
  return c;
}

TEST(TrainerTest, StateStatsAndGraspState) {
  auto ds = MakeDataset(3);
  auto stats = ComputeStateStats(ds, {0, 1, 2});
  EXPECT_NEAR(stats.mean[0],
              (ds.grasps[0].pose[0] + ds.grasps[1].pose[0] + ds.grasps[2].pose[0]) / 3, 1e-6);
  // Slot 5 is never occupied: occupancy mean 0, std floored.
  EXPECT_EQ(stats.mean[model::OccupancyDim(5)], 0.f);
  EXPECT_FLOAT_EQ(stats.std[model::OccupancyDim(5)], 1e-3f);
  auto x = GraspState(ds.grasps[1], stats);
  ASSERT_EQ(x.size(), static_cast<size_t>(kStateDim));
  EXPECT_EQ(x[model::OccupancyDim(0)], 1.f);
  EXPECT_EQ(x[model::CoordinateDim(1, 2)], ds.grasps[1].contacts[1].xyz[2]);
  // Unoccupied coordinates sit at the mean, i.e. normalise to zero.
  EXPECT_EQ(x[model::CoordinateDim(6, 0)], stats.mean[model::CoordinateDim(6, 0)]);
}

TEST(TrainerTest, UsesPositivesOnlyAndSplitsByObject) {
  auto ds = MakeDataset(4);
  auto trainer = Trainer::Create(ds, TinyModel(), TinyTrain(), "", false);
  ASSERT_TRUE(trainer.ok()) << trainer.status();
  EXPECT_EQ((*trainer)->train_examples().size(), 3u);
  EXPECT_EQ((*trainer)->test_examples().size(), 1u);
  for (const auto& ex : (*trainer)->train_examples()) {
    EXPECT_EQ(ex.text.find("never"), std::string::npos);
  }
  EXPECT_NEAR((*trainer)->LearningRate(0), TinyTrain().lr / TinyTrain().warmup_steps, 1e-12);
  EXPECT_NEAR((*trainer)->LearningRate(TinyTrain().steps), 0.0, 1e-12);
  EXPECT_FALSE((*trainer)->MakeBatch(false, 4, 1).ok() &&
               (*trainer)->Loss(*(*trainer)->MakeBatch(false, 4, 1), 1, nullptr, false).ok())
      << "loss needs cached geometry";
}

TEST(TrainerTest, OneStepLowersTheLossOnAFixedBatch) {
  auto ds = MakeDataset(4);
  auto trainer = Trainer::Create(ds, TinyModel(), TinyTrain(), "", false);
  ASSERT_TRUE(trainer.ok());
  ASSERT_TRUE((*trainer)->CacheGeometry().ok());
  auto batch = (*trainer)->MakeBatch(false, 8, 5);
  ASSERT_TRUE(batch.ok());
  EXPECT_EQ(batch->x1.sizes(), (std::vector<int64_t>{8, kStateDim}));
  auto before = (*trainer)->Loss(*batch, 9, nullptr, false);
  ASSERT_TRUE(before.ok()) << before.status();
  // Untrained: v = 0, so the flow terms equal E[(x1 - x0)^2] > 0.
  EXPECT_GT(before->grasp, 0.5);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE((*trainer)->Step(*batch, 9).ok());
  auto after = (*trainer)->Loss(*batch, 9, nullptr, false);
  ASSERT_TRUE(after.ok());
  EXPECT_LT(after->total, before->total);
  EXPECT_EQ((*trainer)->step(), 3);
}

// The physics-aware terms: finite, in millimetres, zero weight leaves the loss unchanged, and a
// few steps with only the penetration term weighted lower it on a fixed batch.
TEST(TrainerTest, PhysicsAwareTermsAreMeasuredAndCanBeLowered) {
  auto ds = MakeDataset(4);
  auto cfg = TinyTrain();
  auto plain = Trainer::Create(ds, TinyModel(), cfg, "", false);
  cfg.w_penetration = 1.0;
  cfg.w_slot_link = 0.1;
  cfg.w_slot_object = 0.1;
  cfg.physics_warmup_steps = 0;
  auto physics = Trainer::Create(ds, TinyModel(), cfg, "", false);
  ASSERT_TRUE(plain.ok() && physics.ok());
  ASSERT_TRUE((*plain)->CacheGeometry().ok());
  ASSERT_TRUE((*physics)->CacheGeometry().ok());
  auto batch = (*physics)->MakeBatch(false, 8, 5);
  ASSERT_TRUE(batch.ok());
  auto without = (*plain)->Loss(*batch, 9, nullptr, false);
  auto with = (*physics)->Loss(*batch, 9, nullptr, false);
  ASSERT_TRUE(without.ok() && with.ok()) << with.status();
  EXPECT_EQ(without->penetration_mm, 0.0);  // not computed without a weight
  for (double v : {with->penetration_mm, with->slot_link_mm, with->slot_object_mm}) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.0);
  }
  EXPECT_GT(with->slot_link_mm + with->slot_object_mm, 0.0);
  // Same trainer and seed, same flow terms: the warm-up scale adds the weighted physics sum.
  auto unscaled = (*physics)->Loss(*batch, 9, nullptr, false, /*physics_scale=*/0.0);
  ASSERT_TRUE(unscaled.ok());
  EXPECT_NEAR(with->total - unscaled->total,
              with->penetration_mm + 0.1 * with->slot_link_mm + 0.1 * with->slot_object_mm, 1e-3);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE((*physics)->Step(*batch, 9).ok());
  auto after = (*physics)->Loss(*batch, 9, nullptr, false);
  ASSERT_TRUE(after.ok());
  EXPECT_LT(after->slot_link_mm + after->slot_object_mm + after->penetration_mm,
            with->slot_link_mm + with->slot_object_mm + with->penetration_mm);
}

constexpr double kTolerance = 0.3;

// `tiny` overfits a handful of grasps: 25-step Euler samples reproduce each conditioned grasp.
TEST(TrainerTest, TinyOverfitsAndEulerSamplingReproducesGrasps) {
  torch::set_num_threads(1);
  auto ds = MakeDataset(4);
  // One instruction per grasp: each (object, text) condition has a single answer to memorise.
  const char* texts[] = {"hold the mug body firmly", "grasp the mug by the handle",
                         "lift the mug from above", "pick up the mug"};
  for (size_t i = 0; i < ds.positives.size(); ++i) ds.positives[i].text = texts[i % 4];
  auto cfg = TinyTrain();
  const char* env_steps = std::getenv("NEGRASP_OVERFIT_STEPS");
  cfg.steps = env_steps ? std::atoi(env_steps) : 400;
  cfg.batch_size = 12;
  cfg.seg_steps = 20;
  cfg.grasps_per_object = 1;
  cfg.text_dropout = 0.0;
  cfg.log_every = 100;
  const std::string dir = ::testing::TempDir() + "/trainer_overfit";
  std::filesystem::remove_all(dir);
  auto trainer = Trainer::Create(ds, TinyModel(), cfg, dir, false);
  ASSERT_TRUE(trainer.ok());
  ASSERT_TRUE((*trainer)->Run().ok());
  auto& gen = (*trainer)->generator();
  // Each sample must land near its own grasp, and nearer to it than to any other grasp.
  std::vector<torch::Tensor> targets;
  for (const auto& ex : (*trainer)->train_examples()) {
    targets.push_back(
        gen.Normalize(torch::tensor(GraspState(ds.grasps[ex.grasp], gen.stats())).unsqueeze(0)));
  }
  double worst = 0;
  for (size_t e = 0; e < targets.size(); ++e) {
    const auto& ex = (*trainer)->train_examples()[e];
    const auto& obj = ds.objects[ex.object];
    auto points = torch::from_blob(const_cast<std::array<float, 3>*>(obj.points.data()),
                                   {static_cast<int64_t>(obj.points.size()), 3}, torch::kFloat);
    auto memory = gen.PrepareMemory(points, {ex.text});
    ASSERT_TRUE(memory.ok());
    auto x = gen.SampleEuler(**memory, 0, 4, 25, 123);
    ASSERT_TRUE(x.ok());
    // Pose and occupancies everywhere; coordinates of the occupied slots 0..2 (dims < 40).
    auto err = [&](const torch::Tensor& t) { return (*x - t).abs().narrow(1, 0, 40).mean(1); };
    auto own = err(targets[e]);
    worst = std::max(worst, own.max().item<double>());
    for (size_t o = 0; o < targets.size(); ++o) {
      if (o == e) continue;
      EXPECT_TRUE((own < err(targets[o])).all().item<bool>()) << e << " vs " << o;
    }
    std::cerr << "example " << e << ": mean abs error per sample " << own << "\n";
  }
  EXPECT_LT(worst, kTolerance) << "mean abs error in normalised units";

  // The checkpoint it wrote loads and resumes at the final step.
  auto resumed = Trainer::Create(ds, TinyModel(), cfg, dir, /*resume=*/true);
  ASSERT_TRUE(resumed.ok()) << resumed.status();
  EXPECT_EQ((*resumed)->step(), cfg.steps);
}

}  // namespace
}  // namespace negrasp::train
