#include "common/steering/gaussian_scene.h"

#include <cmath>

namespace negrasp::steering {

StateCodec SceneCodec() {
  std::vector<float> mean(kStateDim, 0.f), std(kStateDim, 1.f);
  for (int s = 0; s < kNumContactSlots; ++s) {
    const int base = kContactOffset + s * kContactSlotDim;
    for (int d = 0; d < 3; ++d) std[base + d] = kSceneContactScale_m;
    mean[base + 3] = 0.5f;
    std[base + 3] = 0.5f;
  }
  return *StateCodec::Create(mean, std);
}

std::vector<Eigen::Vector3f> SpherePoints(int n, float radius_m, float z_min) {
  std::vector<Eigen::Vector3f> pts;
  const float golden = static_cast<float>(M_PI) * (3.f - std::sqrt(5.f));
  const float z_top = 1.f;
  for (int i = 0; i < n; ++i) {
    const float z = z_top - (z_top - z_min) * (i + 0.5f) / n;
    const float rho = std::sqrt(1.f - z * z);
    pts.emplace_back(radius_m * rho * std::cos(golden * i), radius_m * rho * std::sin(golden * i),
                     radius_m * z);
  }
  return pts;
}

GaussianTarget UniformTarget(float stddev) {
  GaussianTarget g;
  g.mean.assign(kStateDim, 0.f);
  g.stddev.assign(kStateDim, stddev);
  return g;
}

void SetContactSlots(const std::vector<Eigen::Vector3f>& slots_m, float contact_std,
                     GaussianTarget* target) {
  for (int s = 0; s < kNumContactSlots; ++s) {
    const int base = kContactOffset + s * kContactSlotDim;
    const bool occupied = s < static_cast<int>(slots_m.size());
    for (int d = 0; d < 3; ++d) {
      target->mean[base + d] = occupied ? slots_m[s][d] / kSceneContactScale_m : 0.f;
      target->stddev[base + d] = contact_std;
    }
    target->mean[base + 3] = occupied ? 1.f : -1.f;
    target->stddev[base + 3] = 0.1f;
  }
}

}  // namespace negrasp::steering
