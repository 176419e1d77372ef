// Timings of the ShadowHand model and hand-object measures (figures for the report; no asserts).
//   build-*/bench/hand_bench --benchmark_min_time=0.2
// libtorch runs with its default of 1 intra-op thread unless --threads is set via
// NEGRASP_TORCH_THREADS.

#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdlib>

#include "common/geometry/primitives.h"
#include "common/hand/hand_object.h"
#include "common/hand/shadow_hand.h"

namespace negrasp::hand {
namespace {

std::array<double, kPoseDim> NearMugPose() {
  std::array<double, kPoseDim> pose{};
  // Palm (normal -y) facing the mug body from +y, 3 mm proud of its surface.
  pose[1] = 0.04 + 0.0111 + 0.003;
  pose[2] = -0.07;
  for (int j = 0; j < kNumJoints; ++j) pose[kJointOffset + j] = CanonicalJoints()[j];
  return pose;
}

geometry::TriangleMesh Mug() {
  geometry::TriangleMesh body = geometry::MakeCylinder(0.04f, 0.10f, 64);
  geometry::SetAllFaceLabels(&body, 0, "mug_body");
  geometry::TriangleMesh handle = geometry::MakeTorusSegment(
      0.03f, 0.006f, -1.5f, 1.5f, 24, 12,
      Eigen::Translation3f(0.04f, 0, 0) * Eigen::AngleAxisf(1.5707963f, Eigen::Vector3f::UnitX()));
  geometry::SetAllFaceLabels(&handle, 1, "mug_handle");
  return geometry::MergeMeshes({body, handle});
}

void BM_LinkTransformsEigen(benchmark::State& state) {
  const auto& hand = ShadowHandModel::Default();
  const auto pose = NearMugPose();
  for (auto _ : state) benchmark::DoNotOptimize(hand.LinkTransformsEigen(pose.data()));
}
BENCHMARK(BM_LinkTransformsEigen);

void BM_SurfacePointsEigen(benchmark::State& state) {
  const auto& hand = ShadowHandModel::Default();
  const auto pose = NearMugPose();
  for (auto _ : state) benchmark::DoNotOptimize(hand.SurfacePointsEigen(pose.data()));
}
BENCHMARK(BM_SurfacePointsEigen);

void BM_TorchSurfacePoints(benchmark::State& state) {
  if (const char* t = std::getenv("NEGRASP_TORCH_THREADS")) torch::set_num_threads(std::atoi(t));
  const auto& hand = ShadowHandModel::Default();
  const torch::Tensor pose = torch::zeros({state.range(0), kPoseDim});
  torch::NoGradGuard no_grad;
  for (auto _ : state) benchmark::DoNotOptimize(hand.SurfacePoints(pose));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_TorchSurfacePoints)->Arg(16)->Arg(256);

void BM_TorchSurfacePointsBackward(benchmark::State& state) {
  const auto& hand = ShadowHandModel::Default();
  for (auto _ : state) {
    torch::Tensor pose = torch::zeros({state.range(0), kPoseDim}).requires_grad_(true);
    hand.SurfacePoints(pose).square().sum().backward();
    benchmark::DoNotOptimize(pose.grad());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_TorchSurfacePointsBackward)->Arg(16)->Arg(256);

void BM_HandPenetrationIntoMesh(benchmark::State& state) {
  auto collider = geometry::MeshCollider::Create(Mug());
  const auto pose = NearMugPose();
  HandMeshPenetration pen;
  for (auto _ : state) {
    pen = HandPenetrationIntoMesh(**collider, pose.data());
    benchmark::DoNotOptimize(pen);
  }
  state.counters["depth_mm"] = pen.max_depth_m * 1e3;
  state.counters["min_signed_mm"] = pen.min_signed_distance_m * 1e3;
  state.counters["faces"] = static_cast<double>((*collider)->mesh().triangles.size());
}
BENCHMARK(BM_HandPenetrationIntoMesh)->Unit(benchmark::kMicrosecond);

void BM_LinkContactsWithCloud(benchmark::State& state) {
  const geometry::PointCloud cloud = geometry::SampleSurface(Mug(), state.range(0), 1);
  geometry::PointKdTree tree(cloud.points);
  const auto pose = NearMugPose();
  int in_contact = 0;
  for (auto _ : state) {
    in_contact = LinkContactsWithCloud(tree, pose.data(), 0.004).num_links_in_contact;
    benchmark::DoNotOptimize(in_contact);
  }
  state.counters["links_in_contact"] = in_contact;
}
BENCHMARK(BM_LinkContactsWithCloud)->Arg(2048)->Arg(8192)->Unit(benchmark::kMicrosecond);

void BM_MaxObjectPointDepthInHand(benchmark::State& state) {
  const geometry::PointCloud cloud = geometry::SampleSurface(Mug(), 8192, 1);
  geometry::PointKdTree tree(cloud.points);
  const auto pose = NearMugPose();
  for (auto _ : state) benchmark::DoNotOptimize(MaxObjectPointDepthInHand(tree, pose.data()));
}
BENCHMARK(BM_MaxObjectPointDepthInHand)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace negrasp::hand

BENCHMARK_MAIN();
