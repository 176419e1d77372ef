// The sampler service: explicit limits, reproducibility under concurrency (cross-request
// batching must not change a seeded result), and a model that fails to load keeping the binary
// NOT_SERVING. Uses the shipped checkpoint (models/small, or $NEGRASP_MODEL_DIR).
#include "services/sampler/sampler_service.h"

#include <grpcpp/grpcpp.h>
#include <torch/torch.h>

#include <cstdlib>
#include <thread>

#include "common/convert/convert.h"
#include "common/hand/shadow_hand.h"
#include "common/model/grasp_generator.h"
#include "common/objects/objects.h"
#include "common/testing/service_process.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/sampler/velocity_batcher.h"

namespace negrasp::sampler {
namespace {

using ::testing::HasSubstr;

std::string ModelDir() {
  if (const char* env = std::getenv("NEGRASP_MODEL_DIR")) return env;
  return std::string(std::getenv("NEGRASP_SOURCE_DIR")) + "/models/small";
}

v1::SampleRequest Request(const std::string& category, uint64_t object_seed, uint64_t seed) {
  auto object = objects::MakeObject(category, object_seed);
  EXPECT_TRUE(object.ok());
  geometry::PointCloud cloud = objects::SampleObjectPoints(*object, 1024, object_seed + 1);
  v1::SampleRequest r;
  convert::CloudToProto(cloud, r.mutable_points());
  r.set_prompt_a("Grasp the " + category + " by the body.");
  r.set_prompt_b("Grasp the " + category + " by the handle");
  for (int i = 0; i < static_cast<int>(cloud.labels.size()); ++i) {
    if (cloud.labels[i] == 1) r.add_forbidden_indices(i);
  }
  r.mutable_steering()->set_num_particles(8);
  r.mutable_steering()->set_num_steps(12);
  r.mutable_steering()->set_seed(seed);
  return r;
}

class SamplerServiceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { torch::set_num_threads(1); }
  void SetUp() override {
    auto generator = model::GraspGenerator::Load(ModelDir());
    ASSERT_TRUE(generator.ok()) << "the shipped checkpoint must load: " << generator.status();
    service_ = std::make_unique<SamplerService>(nullptr, nullptr);
    service_->SetModel(std::move(*generator), "test", BatcherOptions{});
  }
  std::unique_ptr<SamplerService> service_;
};

TEST_F(SamplerServiceTest, LimitsAreExplicitInvalidArguments) {
  struct Case {
    std::function<void(v1::SampleRequest*)> mutate;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[](v1::SampleRequest* r) { r->mutable_steering()->set_num_particles(257); },
       "num_particles"},
      {[](v1::SampleRequest* r) { r->mutable_steering()->set_num_steps(201); }, "num_steps"},
      {[](v1::SampleRequest* r) { r->mutable_points()->Clear(); }, "points: empty point cloud"},
      {[](v1::SampleRequest* r) {
         r->mutable_points()->Clear();
         for (int i = 0; i < 3 * (kMaxPoints + 1); ++i) r->mutable_points()->add_xyz(0.f);
       }, "exceed the limit of 20000"},
      {[](v1::SampleRequest* r) { r->set_prompt_a(std::string(kMaxPromptChars + 1, 'a')); },
       "prompt_a"},
      {[](v1::SampleRequest* r) { r->add_forbidden_indices(1 << 20); }, "forbidden_indices"},
      {[](v1::SampleRequest* r) { r->mutable_points()->set_xyz(7, std::nanf("")); },
       "points.xyz[7]: not finite"},
      {[](v1::SampleRequest* r) {
         r->mutable_steering()->set_window_set(true);
         r->mutable_steering()->set_window_lo(0);
         r->mutable_steering()->set_window_hi(99);
       }, "window"},
  };
  for (const Case& c : cases) {
    v1::SampleRequest request = Request("mug", 3, 1);
    c.mutate(&request);
    v1::SampleResponse response;
    absl::Status s = service_->Run(request, nullptr, &response);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << c.message << ": " << s;
    EXPECT_THAT(std::string(s.message()), HasSubstr(c.message));
  }
}

TEST_F(SamplerServiceTest, ResponseCarriesParticlesAndDiagnostics) {
  v1::SampleRequest request = Request("mug", 3, 5);
  v1::SampleResponse response;
  ASSERT_TRUE(service_->Run(request, nullptr, &response).ok());
  ASSERT_EQ(response.particles_size(), 8);
  ASSERT_GE(response.selected(), 0);
  ASSERT_LT(response.selected(), 8);
  const auto& d = response.diagnostics();
  EXPECT_EQ(d.unique_particles_size(), 12);
  EXPECT_EQ(d.guidance_firing_rate_size(), 12);
  EXPECT_EQ(d.potential_size(), 8);
  // R = {10, 20} at S = 25 scales to {5, 10} at S = 12.
  ASSERT_EQ(d.resampling_size(), 2);
  EXPECT_EQ(d.resampling(0).step(), 5);
  EXPECT_EQ(d.resampling(0).ancestors_size(), 8);
  EXPECT_EQ(d.seed(), 5u);
  EXPECT_GT(d.timings().total_s(), 0);
  for (const auto& p : response.particles()) {
    ASSERT_EQ(p.pose().joints_size(), 22);
    EXPECT_EQ(p.contacts_size(), 8);
    // Returned joints are executable: within the ShadowHand limits.
    for (int j = 0; j < 22; ++j) {
      EXPECT_GE(p.pose().joints(j), hand::JointLower(j) - 1e-6) << hand::JointName(j);
      EXPECT_LE(p.pose().joints(j), hand::JointUpper(j) + 1e-6) << hand::JointName(j);
    }
  }
}

TEST_F(SamplerServiceTest, SeededRequestIsReproducibleAloneAndUnderConcurrency) {
  const v1::SampleRequest request = Request("mug", 3, 11);
  v1::SampleResponse alone, again;
  ASSERT_TRUE(service_->Run(request, nullptr, &alone).ok());
  ASSERT_TRUE(service_->Run(request, nullptr, &again).ok());
  // Timings differ run to run; everything else must be identical.
  alone.mutable_diagnostics()->clear_timings();
  again.mutable_diagnostics()->clear_timings();
  EXPECT_EQ(alone.SerializeAsString(), again.SerializeAsString());
  // The same request while three others share the batcher's forward passes.
  v1::SampleResponse concurrent;
  std::vector<std::thread> others;
  for (int i = 0; i < 3; ++i) {
    others.emplace_back([&, i] {
      v1::SampleRequest other = Request(i == 0 ? "kettle" : "teapot", 10 + i, 100 + i);
      v1::SampleResponse r;
      EXPECT_TRUE(service_->Run(other, nullptr, &r).ok());
    });
  }
  ASSERT_TRUE(service_->Run(request, nullptr, &concurrent).ok());
  for (auto& t : others) t.join();
  EXPECT_EQ(concurrent.selected(), alone.selected());
  ASSERT_EQ(concurrent.particles_size(), alone.particles_size());
  for (int k = 0; k < alone.particles_size(); ++k) {
    const auto& a = alone.particles(k).pose();
    const auto& b = concurrent.particles(k).pose();
    for (int j = 0; j < 22; ++j) EXPECT_NEAR(a.joints(j), b.joints(j), 1e-5) << k << "/" << j;
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.translation(j), b.translation(j), 1e-6);
  }
}

TEST(SamplerBinaryTest, ModelThatFailsToLoadStaysNotServing) {
  auto process = testing::ServiceProcess::Start("negrasp-sampler", {"--model_dir=/nonexistent"});
  ASSERT_TRUE(process.ok()) << process.status();
  absl::Status serving = (*process)->WaitServing(std::chrono::seconds(3));
  EXPECT_FALSE(serving.ok());
  EXPECT_THAT(std::string(serving.message()), HasSubstr("NOT_SERVING"));
  EXPECT_THAT((*process)->ReadLog(), HasSubstr("model_load_failed"));
  EXPECT_EQ((*process)->Terminate(), 0);
}

}  // namespace
}  // namespace negrasp::sampler
