// VelocityPerRowTime (rows of concurrent requests batched at different flow times) must equal
// Velocity evaluated at each row's own time.
#include <torch/torch.h>

#include "common/model/grasp_generator.h"
#include "common/model/modules.h"
#include "gtest/gtest.h"

namespace negrasp::model {
namespace {

TEST(PerRowTimeTest, EqualsPerTimeVelocityRowByRow) {
  torch::manual_seed(3);
  auto config = ModelConfig::Preset("tiny");
  ASSERT_TRUE(config.ok());
  auto gen = GraspGenerator::Create(
      *config, Tokenizer::Build({"grasp the mug by the body", "grasp the mug by the handle"}),
      StateStats::Identity());
  ASSERT_TRUE(gen.ok()) << gen.status();
  // Give the zero-initialised heads and gates values, so the velocity is not identically zero.
  {
    torch::NoGradGuard no_grad;
    for (auto& p : (*gen)->TrainableParameters()) p.add_(0.05 * torch::randn_like(p));
  }
  auto memory = (*gen)->PrepareMemory(torch::rand({256, 3}) * 0.1,
                                      {"grasp the mug by the body", "grasp the mug by the handle"});
  ASSERT_TRUE(memory.ok()) << memory.status();
  const auto x = torch::randn({6, 60});
  const std::vector<float> t = {0.f, 0.5f, 0.5f, 0.9f, 0.f, 0.2f};
  const std::vector<int> prompts = {0, 1, 0, 1, 1, 0};
  auto batched = (*gen)->VelocityPerRowTime(x, t, **memory, prompts);
  ASSERT_TRUE(batched.ok()) << batched.status();
  EXPECT_GT(batched->velocity.abs().max().item<float>(), 0.f);
  for (int i = 0; i < 6; ++i) {
    auto alone = (*gen)->Velocity(x.narrow(0, i, 1), t[i], **memory, {prompts[i]});
    ASSERT_TRUE(alone.ok());
    EXPECT_TRUE(torch::allclose(batched->velocity.narrow(0, i, 1), alone->velocity, 1e-5, 1e-6))
        << "row " << i;
  }
  EXPECT_EQ((*gen)->VelocityPerRowTime(x, {0.f}, **memory, prompts).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace negrasp::model
