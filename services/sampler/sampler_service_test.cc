// The sampler service: explicit limits, reproducibility under concurrency (cross-request
// batching must not change a seeded result), and a model that fails to load keeping the binary
// NOT_SERVING. Uses the shipped checkpoint (models/small, or $NEGRASP_MODEL_DIR).
#include "services/sampler/sampler_service.h"

#include <grpcpp/grpcpp.h>
#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <thread>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/convert/convert.h"
#include "common/hand/shadow_hand.h"
#include "common/model/grasp_generator.h"
#include "common/objects/objects.h"
#include "common/testing/service_process.h"
#include "common/testing/source_dir.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/sampler/selection_geometry.h"
#include "services/sampler/velocity_batcher.h"

namespace negrasp::sampler {
namespace {

using ::testing::HasSubstr;

std::string ModelDir() {
  if (const char* env = std::getenv("NEGRASP_MODEL_DIR")) return env;
  return testing::SourceDir() + "/models/small";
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
       },
       "exceed the limit of 20000"},
      {[](v1::SampleRequest* r) { r->set_prompt_a(std::string(kMaxPromptChars + 1, 'a')); },
       "prompt_a"},
      {[](v1::SampleRequest* r) { r->add_forbidden_indices(1 << 20); }, "forbidden_indices"},
      {[](v1::SampleRequest* r) { r->mutable_points()->set_xyz(7, std::nanf("")); },
       "points.xyz[7]: not finite"},
      {[](v1::SampleRequest* r) { r->mutable_steering()->mutable_refine()->set_top_k(65); },
       "steering.refine.top_k"},
      {[](v1::SampleRequest* r) { r->mutable_steering()->mutable_refine()->set_steps(-1); },
       "steering.refine.steps"},
      {[](v1::SampleRequest* r) {
         r->mutable_steering()->mutable_refine()->set_penetration_tolerance_m(2.f);
       },
       "steering.refine.penetration_tolerance_m"},
      {[](v1::SampleRequest* r) { r->mutable_points()->mutable_normals()->Resize(6, 0.f); },
       "points.normals: length 6"},
      {[](v1::SampleRequest* r) {
         for (int k = 0; k < 3; ++k) r->mutable_points()->set_normals(3 + k, 0.f);
       },
       "points.normals[1]"},
      {[](v1::SampleRequest* r) {
         r->mutable_steering()->set_window_set(true);
         r->mutable_steering()->set_window_lo(0);
         r->mutable_steering()->set_window_hi(99);
       },
       "window"},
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

// The teapot's spout (label 1) and handle (label 2) as two forbidden parts, one prompt B each.
v1::SampleRequest TwoPartRequest(uint64_t seed) {
  auto object = objects::MakeObject("teapot", 4);
  EXPECT_TRUE(object.ok());
  geometry::PointCloud cloud = objects::SampleObjectPoints(*object, 1024, 5);
  v1::SampleRequest r;
  convert::CloudToProto(cloud, r.mutable_points());
  r.set_prompt_a("Grasp the teapot by the body.");
  for (const auto& [label, prompt] : std::vector<std::pair<int, std::string>>{
           {2, "Grasp the teapot by the handle"}, {1, "Grasp the teapot by the spout"}}) {
    v1::ForbiddenPart* part = r.add_forbidden_parts();
    part->set_prompt_b(prompt);
    for (int i = 0; i < static_cast<int>(cloud.labels.size()); ++i) {
      if (cloud.labels[i] == label) part->add_forbidden_indices(i);
    }
    EXPECT_GT(part->forbidden_indices_size(), 0) << prompt;
  }
  r.mutable_steering()->set_num_particles(8);
  r.mutable_steering()->set_num_steps(12);
  r.mutable_steering()->set_seed(seed);
  return r;
}

TEST_F(SamplerServiceTest, ForbiddenPartsAreValidatedNamingTheField) {
  struct Case {
    std::function<void(v1::SampleRequest*)> mutate;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[](v1::SampleRequest* r) { r->set_prompt_b("Grasp the teapot by the lid"); },
       "prompt_b: set alongside forbidden_parts"},
      {[](v1::SampleRequest* r) { r->add_forbidden_indices(0); },
       "forbidden_indices: set alongside forbidden_parts"},
      {[](v1::SampleRequest* r) { r->mutable_forbidden_parts(1)->clear_prompt_b(); },
       "forbidden_parts[1].prompt_b: empty"},
      {[](v1::SampleRequest* r) {
         r->mutable_forbidden_parts(0)->set_prompt_b(std::string(kMaxPromptChars + 1, 'b'));
       },
       "forbidden_parts[0].prompt_b: longer than 1000"},
      {[](v1::SampleRequest* r) { r->mutable_forbidden_parts(1)->clear_forbidden_indices(); },
       "forbidden_parts[1].forbidden_indices: empty"},
      {[](v1::SampleRequest* r) { r->mutable_forbidden_parts(1)->set_forbidden_indices(2, 1024); },
       "forbidden_parts[1].forbidden_indices[2]: 1024 outside [0, 1024)"},
      {[](v1::SampleRequest* r) { r->mutable_forbidden_parts(0)->set_forbidden_indices(0, -1); },
       "forbidden_parts[0].forbidden_indices[0]: -1 outside"},
      {[](v1::SampleRequest* r) {
         while (r->forbidden_parts_size() <= v1::kMaxForbiddenParts) {
           *r->add_forbidden_parts() = r->forbidden_parts(0);
         }
       },
       "forbidden_parts: 17 parts exceed the limit of 16"},
  };
  for (const Case& c : cases) {
    v1::SampleRequest request = TwoPartRequest(1);
    c.mutate(&request);
    v1::SampleResponse response;
    absl::Status s = service_->Run(request, nullptr, &response);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << c.message << ": " << s;
    EXPECT_THAT(std::string(s.message()), HasSubstr(c.message));
  }
}

TEST_F(SamplerServiceTest, OneForbiddenPartIsThePromptBFieldsBitForBit) {
  const v1::SampleRequest single = Request("mug", 3, 9);
  v1::SampleRequest listed = single;
  listed.clear_prompt_b();
  listed.clear_forbidden_indices();
  v1::ForbiddenPart* part = listed.add_forbidden_parts();
  part->set_prompt_b(single.prompt_b());
  *part->mutable_forbidden_indices() = single.forbidden_indices();
  v1::SampleResponse a, b;
  ASSERT_TRUE(service_->Run(single, nullptr, &a).ok());
  ASSERT_TRUE(service_->Run(listed, nullptr, &b).ok());
  ASSERT_EQ(a.particles_size(), b.particles_size());
  for (int k = 0; k < a.particles_size(); ++k) {
    EXPECT_EQ(a.particles(k).SerializeAsString(), b.particles(k).SerializeAsString()) << k;
  }
  EXPECT_EQ(a.selected(), b.selected());
  EXPECT_EQ(a.diagnostics().prompt_b_rows(), b.diagnostics().prompt_b_rows());
  EXPECT_GT(a.diagnostics().prompt_b_rows(), 0);
}

TEST_F(SamplerServiceTest, SeveralForbiddenPartsMeasureClearanceFromTheirUnion) {
  v1::SampleRequest two = TwoPartRequest(3);
  // Unrefined, so each particle's clearance is its returned pose's.
  two.mutable_steering()->mutable_refine()->set_mode(v1::REFINE_MODE_OFF);
  v1::SampleResponse response;
  absl::Status s = service_->Run(two, nullptr, &response);
  ASSERT_TRUE(s.ok()) << s;
  ASSERT_EQ(response.particles_size(), 8);
  EXPECT_GT(response.diagnostics().prompt_b_rows(), 0);

  const auto& xyz = two.points().xyz();
  auto region = [&](const std::vector<const v1::ForbiddenPart*>& parts) {
    std::vector<Eigen::Vector3f> points;
    for (const v1::ForbiddenPart* part : parts) {
      for (int i : part->forbidden_indices()) {
        points.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
      }
    }
    return geometry::PointKdTree(points);
  };
  const geometry::PointKdTree both = region({&two.forbidden_parts(0), &two.forbidden_parts(1)});
  const geometry::PointKdTree first = region({&two.forbidden_parts(0)});
  const geometry::PointKdTree second = region({&two.forbidden_parts(1)});
  int nearer_than_first = 0, nearer_than_second = 0;
  for (const v1::Particle& p : response.particles()) {
    const std::array<float, hand::kPoseDim> pose_f = convert::PoseFromProto(p.pose());
    std::array<double, hand::kPoseDim> pose;
    std::copy(pose_f.begin(), pose_f.end(), pose.begin());
    EXPECT_NEAR(p.clearance_m(), SignedForbiddenClearance(both, pose.data()), 1e-4);
    nearer_than_first += p.clearance_m() < SignedForbiddenClearance(first, pose.data()) - 1e-4;
    nearer_than_second += p.clearance_m() < SignedForbiddenClearance(second, pose.data()) - 1e-4;
  }
  // Neither part alone is the F measured: some hand is nearer to the other part.
  EXPECT_GT(nearer_than_first + nearer_than_second, 0);

  // The same request again: the same particles (per-part guidance is seeded like the rest).
  v1::SampleResponse again;
  ASSERT_TRUE(service_->Run(two, nullptr, &again).ok());
  for (int k = 0; k < response.particles_size(); ++k) {
    EXPECT_EQ(response.particles(k).SerializeAsString(), again.particles(k).SerializeAsString());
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

TEST_F(SamplerServiceTest, RefinesTheTopCandidatesAndReportsBeforeAndAfter) {
  v1::SampleRequest request = Request("mug", 3, 5);
  request.mutable_steering()->mutable_refine()->set_top_k(3);
  v1::SampleResponse refined;
  ASSERT_TRUE(service_->Run(request, nullptr, &refined).ok());
  const auto& d = refined.diagnostics();
  EXPECT_TRUE(d.refined());
  ASSERT_EQ(d.candidate_order_size(), 3);
  EXPECT_EQ(d.candidate_order(0), refined.selected());
  EXPECT_GT(d.timings().refine_s(), 0);
  int reports = 0;
  for (const auto& p : refined.particles()) {
    if (!p.has_refinement()) continue;
    ++reports;
    const v1::RefinementReport& r = p.refinement();
    EXPECT_GE(r.before().max_penetration_mm(), 0);
    EXPECT_EQ(r.unrefined_pose().joints_size(), 22);
    if (r.accepted()) {
      EXPECT_LE(r.after().max_penetration_mm(), r.before().max_penetration_mm() + 0.01f);
      // Never closer to F than before, distances beyond the 10 mm margin counted as the margin.
      EXPECT_GE(std::min(r.after().forbidden_distance_mm(), 10.f),
                std::min(r.before().forbidden_distance_mm(), 10.f) - 1e-3f);
    } else {
      EXPECT_FALSE(r.rejected_reason().empty());
    }
  }
  EXPECT_EQ(reports, 3);
  // Off: no reports, no order, and the unrefined particles.
  request.mutable_steering()->mutable_refine()->set_mode(v1::REFINE_MODE_OFF);
  v1::SampleResponse plain;
  ASSERT_TRUE(service_->Run(request, nullptr, &plain).ok());
  EXPECT_FALSE(plain.diagnostics().refined());
  EXPECT_EQ(plain.diagnostics().candidate_order_size(), 0);
  for (const auto& p : plain.particles()) EXPECT_FALSE(p.has_refinement());
  // The same seed samples the same particles: a refined particle's unrefined pose is the plain
  // run's pose.
  for (int k = 0; k < refined.particles_size(); ++k) {
    if (!refined.particles(k).has_refinement()) continue;
    const auto& before = refined.particles(k).refinement().unrefined_pose();
    for (int j = 0; j < 22; ++j) {
      EXPECT_NEAR(before.joints(j), plain.particles(k).pose().joints(j), 1e-5);
    }
  }
  // Single: off unless asked for.
  request.mutable_steering()->set_mode(v1::STEERING_MODE_SINGLE);
  request.mutable_steering()->mutable_refine()->set_mode(v1::REFINE_MODE_UNSPECIFIED);
  v1::SampleResponse single;
  ASSERT_TRUE(service_->Run(request, nullptr, &single).ok());
  EXPECT_FALSE(single.diagnostics().refined());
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
  ASSERT_EQ(concurrent.particles_size(), alone.particles_size());
  // Batched forwards differ from solo ones by a few ulps; the sampled particles agree to float
  // precision. Refinement is not continuous in its input (a nearest object point or an active
  // hinge can switch), so the refined particles are compared before refinement.
  for (int k = 0; k < alone.particles_size(); ++k) {
    const bool refined = alone.particles(k).has_refinement();
    ASSERT_EQ(concurrent.particles(k).has_refinement(), refined);
    const auto& a =
        refined ? alone.particles(k).refinement().unrefined_pose() : alone.particles(k).pose();
    const auto& b = refined ? concurrent.particles(k).refinement().unrefined_pose()
                            : concurrent.particles(k).pose();
    for (int j = 0; j < 22; ++j) EXPECT_NEAR(a.joints(j), b.joints(j), 1e-5) << k << "/" << j;
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.translation(j), b.translation(j), 1e-6);
  }
}

// record_lookahead only records: a fixed-seed request returns the same particles, selection and
// diagnostics with and without it, plus every step's look-ahead in the documented layout.
TEST_F(SamplerServiceTest, RecordingTheLookaheadReturnsTheSameGrasp) {
  v1::SampleRequest request = Request("mug", 3, 21);
  v1::SampleResponse plain, recorded;
  ASSERT_TRUE(service_->Run(request, nullptr, &plain).ok());
  request.set_record_lookahead(true);
  ASSERT_TRUE(service_->Run(request, nullptr, &recorded).ok());
  EXPECT_FALSE(plain.has_lookahead());
  ASSERT_TRUE(recorded.has_lookahead());
  const v1::LookaheadTrajectories lookahead = recorded.lookahead();
  recorded.clear_lookahead();
  plain.mutable_diagnostics()->clear_timings();
  recorded.mutable_diagnostics()->clear_timings();
  EXPECT_EQ(plain.SerializeAsString(), recorded.SerializeAsString());

  const int n = 8, s = 12;  // Request(): N 8, S 12.
  EXPECT_EQ(lookahead.num_particles(), n);
  EXPECT_EQ(lookahead.num_steps(), s);
  ASSERT_EQ(lookahead.contacts_size(), s * n * 8 * 4);
  ASSERT_EQ(lookahead.potential_size(), s * n);
  ASSERT_EQ(lookahead.forbidden_distance_m_size(), s * n);
  // The last step's potentials are the ones the diagnostics report.
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(lookahead.potential((s - 1) * n + k), plain.diagnostics().potential(k));
  }
  // Metres in the object frame: the last step's occupied look-ahead contacts lie near the mug
  // (about 10 cm across), the first step's (from noise, t = 0) farther out on average.
  auto mean_radius = [&](int step) {
    double sum = 0;
    int count = 0;
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < 8; ++j) {
        const int at = ((step * n + k) * 8 + j) * 4;
        if (lookahead.contacts(at + 3) <= 0.5f) continue;
        sum += std::hypot(lookahead.contacts(at), lookahead.contacts(at + 1),
                          lookahead.contacts(at + 2));
        ++count;
      }
    }
    return count > 0 ? sum / count : 0.0;
  };
  EXPECT_GT(mean_radius(s - 1), 0.0);
  EXPECT_LT(mean_radius(s - 1), 0.15);
  EXPECT_NE(mean_radius(0), mean_radius(s - 1));
}

TEST_F(SamplerServiceTest, LookaheadOverTheSizeLimitIsRefusedNamingTheField) {
  v1::SampleRequest request = Request("mug", 3, 1);
  request.set_record_lookahead(true);
  request.mutable_steering()->set_num_particles(256);
  request.mutable_steering()->set_num_steps(31);  // 256 x 31 x 34 > 262144
  v1::SampleResponse response;
  absl::Status status = service_->Run(request, nullptr, &response);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << status;
  EXPECT_THAT(std::string(status.message()), HasSubstr("record_lookahead"));
  EXPECT_THAT(std::string(status.message()), HasSubstr("N 256 x S 31"));
  // The same size without recording is a valid request (not run here: 256 particles).
  EXPECT_LE(v1::LookaheadValues(256, 30), v1::kMaxLookaheadValues);
}

// A mode's η is 0 unless the request gives one: bon with churn is the protocol of the churn
// equivalence check, and must not be silently deterministic.
TEST(SteeringConfigFromProtoTest, ExplicitChurnOverridesTheModesZero) {
  v1::SteeringConfig p;
  p.set_mode(v1::STEERING_MODE_BON);
  absl::StatusOr<steering::SteeringConfig> plain = SteeringConfigFromProto(p);
  ASSERT_TRUE(plain.ok()) << plain.status();
  EXPECT_EQ(plain->churn_eta, 0.f);
  EXPECT_FALSE(plain->enable_guidance);
  EXPECT_FALSE(plain->enable_resampling);

  p.set_churn_eta(0.2f);
  absl::StatusOr<steering::SteeringConfig> churned = SteeringConfigFromProto(p);
  ASSERT_TRUE(churned.ok()) << churned.status();
  EXPECT_FLOAT_EQ(churned->churn_eta, 0.2f);
  EXPECT_FALSE(churned->enable_guidance);
  EXPECT_FALSE(churned->enable_resampling);

  v1::SteeringConfig full;
  full.set_mode(v1::STEERING_MODE_FULL);
  full.set_churn_eta_set(true);  // an explicit 0 in full mode: the deterministic ODE
  absl::StatusOr<steering::SteeringConfig> deterministic = SteeringConfigFromProto(full);
  ASSERT_TRUE(deterministic.ok()) << deterministic.status();
  EXPECT_EQ(deterministic->churn_eta, 0.f);
  EXPECT_TRUE(deterministic->enable_resampling);
}

TEST(SamplerBinaryTest, ModelThatFailsToLoadStaysNotServing) {
  auto process = testing::ServiceProcess::Start("negrasp-sampler", {"--model_dir=/nonexistent"});
  ASSERT_TRUE(process.ok()) << process.status();
  absl::Status serving = (*process)->WaitServing(std::chrono::seconds(3));
  EXPECT_FALSE(serving.ok());
  EXPECT_THAT(std::string(serving.message()), HasSubstr("NOT_SERVING"));
  EXPECT_THAT((*process)->ReadLog(), HasSubstr("model_load_failed"));
  // The HTTP port answers in a process that loads libtorch (civetweb did not: metrics_http.h).
  auto metrics =
      testing::HttpGet(absl::StrCat("http://127.0.0.1:", (*process)->metrics_port(), "/metrics"));
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_THAT(*metrics, HasSubstr("negrasp_build_info"));
  EXPECT_EQ((*process)->Terminate(), 0);
}

}  // namespace
}  // namespace negrasp::sampler
