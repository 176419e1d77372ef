// physics_bench: cost of the six-direction stability test per pose (docs/design.md,
// Targets: <= 20 ms per grasp on 2 cores). Prints ms per pose for a stable power grasp,
// an unstable pose (hand backed away: the object falls), a two-finger pinch and
// a mixed batch of 16, with 1 and 2 worker threads, and with the early exits of protocol.h
// as configured: 0 none (the full 1.67 s per direction), 1 the default (falling clear, exact),
// 2 the default and the opt-in at-rest exit (not exact; SimConfig.rest_exit).

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <vector>

#include "common/geometry/primitives.h"
#include "common/physics/physics_validator.h"
#include "common/physics/testing/grasp_fixtures.h"

namespace negrasp::physics {
namespace {

const testing::CylinderGrasp& Power() {
  static const auto* g = new testing::CylinderGrasp(testing::PowerGraspOnCylinder(0.02, 0.16));
  return *g;
}
const testing::CylinderGrasp& Pinch() {
  static const auto* g = new testing::CylinderGrasp(testing::TwoFingerPinch(0.02, 0.16));
  return *g;
}

// Process CPU seconds (all threads): the machine is shared, so wall time alone misleads.
double ProcessCpuSeconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
         1e-6 * u.ru_stime.tv_usec;
}

enum Case { kStable = 0, kFalling = 1, kPinch = 2, kMixed16 = 3, kStableFineMesh = 4 };

void Run(benchmark::State& state, Case which, int threads, int exits) {
  OdeValidatorOptions options;
  options.num_threads = threads;
  auto validator = NewOdePhysicsValidator(options);
  SimConfig config;
  config.early_exit = exits >= 1;
  config.rest_exit = exits >= 2;
  const geometry::TriangleMesh* mesh = &Power().object;
  std::vector<GraspPose> poses;
  switch (which) {
    case kStable:
      poses = {Power().pose};
      break;
    case kFalling: {
      testing::CylinderGrasp open = Power();
      open.pose = testing::Opened(open.pose);
      poses = {testing::MovedAway(open, 0.05)};
      break;
    }
    case kPinch:
      mesh = &Pinch().object;
      poses = {Pinch().pose};
      break;
    case kStableFineMesh: {
      // The same grasp on a 256-segment cylinder (1.5k triangles instead of 190).
      static const geometry::TriangleMesh fine = geometry::MakeCylinder(0.02f, 0.16f, 256);
      mesh = &fine;
      poses = {Power().pose};
      break;
    }
    case kMixed16:
      for (int i = 0; i < 16; ++i) {
        testing::CylinderGrasp open = Power();
        open.pose = testing::Opened(open.pose);
        poses.push_back(i % 2 == 0 ? Power().pose : testing::MovedAway(open, 0.002 * i));
      }
      break;
  }
  int stable = 0;
  int substeps = 0;
  const double cpu0 = ProcessCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    auto results = validator->Validate(*mesh, poses, config);
    if (!results.ok()) {
      state.SkipWithError(std::string(results.status().message()).c_str());
      return;
    }
    stable = 0;
    substeps = 0;
    for (const PoseResult& r : *results) {
      stable += r.stable;
      for (const DirectionResult& d : r.directions) substeps += d.substeps_simulated;
    }
    benchmark::DoNotOptimize(results);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = ProcessCpuSeconds() - cpu0;
  const double n = static_cast<double>(poses.size()) * state.iterations();
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(poses.size()));
  state.counters["wall_ms_per_pose"] = 1000.0 * wall / n;
  state.counters["cpu_ms_per_pose"] = 1000.0 * cpu / n;
  state.counters["substeps_per_pose"] = static_cast<double>(substeps) / poses.size();
  state.counters["stable_poses"] = stable;
  state.counters["threads"] = threads;
}

void BM_Stable(benchmark::State& s) { Run(s, kStable, s.range(0), s.range(1)); }
void BM_Falling(benchmark::State& s) { Run(s, kFalling, s.range(0), s.range(1)); }
void BM_Pinch(benchmark::State& s) { Run(s, kPinch, s.range(0), s.range(1)); }
void BM_Mixed16(benchmark::State& s) { Run(s, kMixed16, s.range(0), s.range(1)); }
void BM_StableFineMesh(benchmark::State& s) { Run(s, kStableFineMesh, s.range(0), s.range(1)); }

// Args: {threads, exits}.
BENCHMARK(BM_Stable)
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({2, 1})
    ->Args({2, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Falling)
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({2, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Pinch)
    ->Args({2, 1})
    ->Args({2, 2})
    ->Args({2, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_StableFineMesh)
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Mixed16)->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace negrasp::physics

BENCHMARK_MAIN();
