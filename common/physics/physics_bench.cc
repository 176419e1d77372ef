// physics_bench: cost of the six-direction stability test per pose (docs/design.md,
// Targets: <= 20 ms per grasp on 2 cores). Prints ms per pose for a stable power grasp,
// an unstable pose (hand backed away: the object falls), a two-finger pinch and
// a mixed batch of 16, with 1 and 2 worker threads, and with the early exits of protocol.h
// as configured: 0 none (the full 1.67 s per direction), 1 the default (falling clear, exact),
// 2 the default and the opt-in at-rest exit (not exact; SimConfig.rest_exit).
// After the benchmarks it checks the target on the stable power grasp, one worker thread, the
// default (full-length) protocol: CPU ms per stable pose over --target_poses runs (default 10;
// 0 skips), printed with "met" or "MISSED"; exit status 3 when missed.
//
//   physics_bench [--benchmark_filter=...] [--target_poses=10]

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

// docs/design.md, Targets: at most 20 ms per grasp for the six-direction test.
constexpr double kTargetMsPerStablePose = 20.0;

// The stable power grasp validated `poses` times on one worker thread with the default
// SimConfig (all 1,200 substeps: only the exact falling-clear exit, which a held grasp never
// takes). Returns the exit status: 0 met, 3 missed, 1 when the pose is not stable.
int CheckStablePoseTarget(int poses) {
  OdeValidatorOptions options;
  options.num_threads = 1;
  auto validator = NewOdePhysicsValidator(options);
  const SimConfig config;
  const std::vector<GraspPose> batch = {Power().pose};
  if (!validator->Validate(Power().object, batch, config).ok()) return 1;  // warm-up
  int substeps = 0;
  const double cpu0 = ProcessCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  for (int i = 0; i < poses; ++i) {
    auto results = validator->Validate(Power().object, batch, config);
    if (!results.ok() || !(*results)[0].stable) {
      std::fprintf(stderr, "the power grasp is not stable: %s\n",
                   results.ok() ? (*results)[0].reason.c_str()
                                : std::string(results.status().message()).c_str());
      return 1;
    }
    substeps = 0;
    for (const DirectionResult& d : (*results)[0].directions) substeps += d.substeps_simulated;
  }
  const double cpu_ms = 1000.0 * (ProcessCpuSeconds() - cpu0) / poses;
  const double wall_ms =
      1000.0 * std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() /
      poses;
  const bool met = cpu_ms <= kTargetMsPerStablePose;
  std::printf(
      "stable pose (power grasp, %zu triangles), 1 thread, %d substeps, %d poses: CPU %.1f ms "
      "per stable pose (wall %.1f ms), target <= %.0f ms: %s\n",
      Power().object.triangles.size(), substeps, poses, cpu_ms, wall_ms, kTargetMsPerStablePose,
      met ? "met" : "MISSED");
  return met ? 0 : 3;
}

}  // namespace
}  // namespace negrasp::physics

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  int target_poses = 10;
  constexpr const char kFlag[] = "--target_poses=";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], kFlag, sizeof(kFlag) - 1) == 0) {
      target_poses = std::atoi(argv[i] + sizeof(kFlag) - 1);
    } else {
      std::fprintf(stderr, "unknown argument %s\n", argv[i]);
      return 1;
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return target_poses > 0 ? negrasp::physics::CheckStablePoseTarget(target_poses) : 0;
}
