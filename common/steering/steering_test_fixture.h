#pragma once
// The fixture of steering_test (steering_*_test.cc): Algorithm 1 against a flow whose exact
// velocity is known in closed form (GaussianFlowField), on a sphere O of radius 5 cm whose upper
// cap is the forbidden region F. The tests check the mathematics of steering, not a trained
// network.

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "common/geometry/point_kdtree.h"
#include "common/steering/gaussian_flow.h"
#include "common/steering/gaussian_scene.h"
#include "common/steering/steering.h"
#include "gtest/gtest.h"

namespace negrasp::steering {

inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

inline std::vector<float> ToVector(const at::Tensor& t) {
  const at::Tensor c = t.to(torch::kFloat).contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

// A target whose first slots_m.size() contact slots sit at `slots_m` (metres) and are occupied,
// the others empty; pose dimensions have distinct means and spreads.
inline GaussianTarget MakeTarget(const std::vector<Eigen::Vector3f>& slots_m, float contact_std_m) {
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
                                     const geometry::PointKdTree* forbidden = nullptr,
                                     const SamplerOptions& options = {}) {
    const geometry::PointKdTree& f = forbidden ? *forbidden : forbidden_;
    return RunSteeredSampler(*field, config, codec_, f, object_,
                             MakeContactProxyGeometryFn(f, object_), options);
  }

  SteeringResult MustRun(const SteeringConfig& config,
                         const geometry::PointKdTree* forbidden = nullptr,
                         const SamplerOptions& options = {}) {
    auto field = Field();
    auto r = Run(config, field.get(), forbidden, options);
    EXPECT_TRUE(r.ok()) << r.status();
    return r.ok() ? *std::move(r) : SteeringResult();
  }

  static constexpr float kRadius = 0.05f;
  StateCodec codec_;
  geometry::PointKdTree object_;
  geometry::PointKdTree forbidden_;
  geometry::PointKdTree far_forbidden_;
  GaussianTarget target_a_, target_b_;
};

}  // namespace negrasp::steering
