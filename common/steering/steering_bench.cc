// steering_bench: the cost of Algorithm 1 itself, per request, with the model taken out.
//
// The velocity field is the closed-form GaussianFlowField (a few elementwise ops on [N, 60]);
// its time is reported as model_ms and subtracted, so overhead_ms is what steering adds on top
// of whatever network is plugged in: look-ahead, gate, orth, k-d tree distances, Φ, weights,
// resampling, churn, the unique count and final selection (contact-proxy geometry here; a real
// FK FinalGeometryFn costs what it costs, in selection_ms). Scene: an object O of 2000 points
// (sphere, r = 5 cm) and a forbidden region F of 2000 points (its upper cap), N 16, S 25.
// torch runs with 1 intra-op thread (steering tensors are tiny). Wall-clock stage counters come
// from SteeringDiagnostics; cpu_overhead_ms (thread CPU time of the request minus that of the
// field) is the figure to quote on a shared machine.
//
//   build-*/bench/steering_bench [--benchmark_filter=Overhead]
#include <benchmark/benchmark.h>
#include <time.h>
#include <torch/torch.h>

#include <cmath>
#include <memory>
#include <vector>

#include "common/steering/gaussian_flow.h"
#include "common/steering/gaussian_scene.h"
#include "common/steering/steering.h"

namespace negrasp::steering {
namespace {

constexpr float kRadius = 0.05f;

// Pose dimensions N(0, 0.5²); contact slots at `slots_m`, normalised spread 0.2 (1 cm).
GaussianTarget Target(const std::vector<Eigen::Vector3f>& slots_m) {
  GaussianTarget g = UniformTarget(0.5f);
  SetContactSlots(slots_m, 0.2f, &g);
  return g;
}

struct Scene {
  StateCodec codec = SceneCodec();
  geometry::PointKdTree object{SpherePoints(2000, kRadius, -1.f)};
  geometry::PointKdTree forbidden{SpherePoints(2000, kRadius, 0.8f)};
  GaussianTarget a = Target({{kRadius, 0, 0},
                             {0, kRadius, 0},
                             {-kRadius, 0, 0},
                             {0.035f, 0, 0.035f},
                             {0, -kRadius, 0},
                             {0.03f, 0.03f, 0.02f}});
  GaussianTarget b = Target({{0.02f, 0, 0.045f}, {0, 0.02f, 0.045f}, {0, 0, kRadius}});
};

// Thread CPU seconds: robust to other processes competing for the 2 cores, unlike wall time.
double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Wraps the closed-form field and books its CPU time, so the benchmark can subtract it.
class CpuTimedField : public VelocityField {
 public:
  explicit CpuTimedField(std::unique_ptr<GaussianFlowField> inner) : inner_(std::move(inner)) {}
  absl::StatusOr<VelocityBatch> Velocity(const at::Tensor& x, float t, const at::Tensor& rows_a,
                                         const std::vector<at::Tensor>& rows_b) override {
    const double start = ThreadCpuSeconds();
    auto out = inner_->Velocity(x, t, rows_a, rows_b);
    cpu_s_ += ThreadCpuSeconds() - start;
    return out;
  }
  double cpu_s() const { return cpu_s_; }

 private:
  std::unique_ptr<GaussianFlowField> inner_;
  double cpu_s_ = 0.0;
};

const Scene& GetScene() {
  static const Scene* scene = new Scene();
  return *scene;
}

void BM_SteeringOverhead(benchmark::State& state) {
  const Scene& scene = GetScene();
  const SteeringMode mode = static_cast<SteeringMode>(state.range(0));
  SteeringConfig config = ConfigForMode(mode);
  const FinalGeometryFn geometry_fn = MakeContactProxyGeometryFn(scene.forbidden, scene.object);
  StageTimings sum;
  double fire = 0.0, cpu_total_s = 0.0, cpu_model_s = 0.0;
  int64_t rows_b = 0;
  for (auto _ : state) {
    CpuTimedField field(*GaussianFlowField::Create(scene.a, scene.b));
    const double cpu_start = ThreadCpuSeconds();
    auto r =
        RunSteeredSampler(field, config, scene.codec, scene.forbidden, scene.object, geometry_fn);
    cpu_total_s += ThreadCpuSeconds() - cpu_start;
    cpu_model_s += field.cpu_s();
    if (!r.ok()) {
      state.SkipWithError(std::string(r.status().message()).c_str());
      return;
    }
    const StageTimings& t = r->diagnostics.timings;
    sum.total_s += t.total_s;
    sum.model_s += t.model_s;
    sum.guidance_s += t.guidance_s;
    sum.distances_s += t.distances_s;
    sum.resampling_s += t.resampling_s;
    sum.integration_s += t.integration_s;
    sum.selection_s += t.selection_s;
    for (float f : r->diagnostics.guidance_fire_rate) fire += f;
    rows_b += r->diagnostics.model_rows_b;
    config.seed++;  // a fresh request each iteration.
  }
  const double n = static_cast<double>(state.iterations());
  auto ms = [&](double s) { return benchmark::Counter(1e3 * s / n); };
  state.counters["total_ms"] = ms(sum.total_s);
  state.counters["model_ms"] = ms(sum.model_s);
  state.counters["overhead_ms"] = ms(sum.total_s - sum.model_s);
  state.counters["guidance_ms"] = ms(sum.guidance_s);
  state.counters["distances_ms"] = ms(sum.distances_s);
  state.counters["resampling_ms"] = ms(sum.resampling_s);
  state.counters["integration_ms"] = ms(sum.integration_s);
  state.counters["selection_ms"] = ms(sum.selection_s);
  state.counters["cpu_overhead_ms"] = ms(cpu_total_s - cpu_model_s);
  state.counters["fire_rate"] = benchmark::Counter(fire / (n * config.num_steps));
  state.counters["rows_b"] = benchmark::Counter(static_cast<double>(rows_b) / n);
  state.SetLabel(std::string(SteeringModeName(mode)));
}
BENCHMARK(BM_SteeringOverhead)
    ->Arg(static_cast<int>(SteeringMode::kSingle))
    ->Arg(static_cast<int>(SteeringMode::kBestOfN))
    ->Arg(static_cast<int>(SteeringMode::kCfg))
    ->Arg(static_cast<int>(SteeringMode::kSmc))
    ->Arg(static_cast<int>(SteeringMode::kFull))
    ->Unit(benchmark::kMillisecond);

// The caller's once-per-request cost: building the two k-d trees.
void BM_BuildTrees2000(benchmark::State& state) {
  const std::vector<Eigen::Vector3f> o = SpherePoints(2000, kRadius, -1.f);
  const std::vector<Eigen::Vector3f> f = SpherePoints(2000, kRadius, 0.8f);
  for (auto _ : state) {
    geometry::PointKdTree object(o), forbidden(f);
    benchmark::DoNotOptimize(object.size() + forbidden.size());
  }
}
BENCHMARK(BM_BuildTrees2000)->Unit(benchmark::kMicrosecond);

// One step's distance work: d(x̂_c, F) and d(x̂_c, O) for N = 16 particles × 8 slots.
void BM_ContactDistancesN16(benchmark::State& state) {
  const Scene& scene = GetScene();
  at::Generator gen = MakeSteeringGenerator(1);
  at::Tensor contacts = at::randn({16, kContactDim}, gen, torch::kFloat);
  for (int s = 0; s < kNumContactSlots; ++s) contacts.select(1, s * kContactSlotDim + 3).fill_(1.f);
  for (auto _ : state) {
    auto d_f = ContactSetDistance(contacts, scene.codec, scene.forbidden);
    auto d_o = ContactSetDistance(contacts, scene.codec, scene.object);
    benchmark::DoNotOptimize(d_f.data());
    benchmark::DoNotOptimize(d_o.data());
  }
}
BENCHMARK(BM_ContactDistancesN16)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace negrasp::steering

int main(int argc, char** argv) {
  torch::set_num_threads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
