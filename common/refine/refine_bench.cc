// refine_bench: wall time of one refinement at the sampler's scale (2048 object points with
// normals, the default RefineConfig) for k = 1, 2, 4 and 8 candidates, on one thread. The budget is
// the sampler's: refinement adds at most 30 % to the p50 of a `full` request, which sampler_bench
// checks end to end.
//
//   build/bench/refine_bench [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include "common/geometry/primitives.h"
#include "common/refine/refine.h"

namespace negrasp::refine {
namespace {

void BM_RefineOpenHandOnCylinder(benchmark::State& state) {
  const geometry::TriangleMesh mesh = geometry::MakeCylinder(0.04f, 0.30f, 128);
  const geometry::PointCloud cloud = geometry::SampleSurface(mesh, 2048, 3);
  const geometry::PointKdTree object(cloud.points);
  const RefineScene scene{&object, &cloud.normals, nullptr, 0.01f};
  const int k = static_cast<int>(state.range(0));
  std::vector<Pose> poses(k);
  std::vector<std::vector<int>> named(k, {hand::kPalm, hand::kFfDistal, hand::kThDistal});
  for (int i = 0; i < k; ++i) {
    poses[i].fill(0.0);
    poses[i][1] = 0.04 + 0.0111 - 0.002 * (i % 4);  // palm 0-6 mm into the cylinder
    poses[i][2] = -0.07;
    poses[i][hand::kJointOffset + 2] = 0.3 + 0.1 * i;  // FFJ1 flexed a little
  }
  for (auto _ : state) {
    auto out = RefineGrasps(scene, poses, named, RefineConfig{});
    if (!out.ok()) state.SkipWithError(std::string(out.status().message()).c_str());
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_RefineOpenHandOnCylinder)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace negrasp::refine

BENCHMARK_MAIN();
