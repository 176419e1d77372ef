// Forward latency of the DiT at batch 32 (16 particles under prompt A + 16 under prompt B, one
// batched call, as the steering's kWithA pass does) on 2 threads, for tiny / small / paper:
//   cached   — memory K/V computed once per request (PrepareMemory), reused by every forward;
//   uncached — memory K/V recomputed in every forward (PrepareMemory inside the loop);
//   per_row  — the training path: every row carries its own copy of the memory K/V (what
//              "expanding K/V per particle" costs). Skipped for paper (minutes per call).
// Prints parameter counts and memory lengths as counters.
//
//   build-model/bench/model_bench [--benchmark_filter=small]

#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdlib>

#include "common/model/cpu_runtime.h"
#include "common/model/grasp_generator.h"
#include "common/model/modules.h"

namespace negrasp::model {
namespace {

constexpr int kBatch = 32;
constexpr int kThreads = 2;
// NEGRASP_BENCH_THREADS overrides the 2 threads (on a shared, overloaded machine one thread
// avoids OpenMP barrier stalls on descheduled threads).
int Threads() {
  const char* env = std::getenv("NEGRASP_BENCH_THREADS");
  return env ? std::atoi(env) : kThreads;
}
const char kPromptA[] = "grasp the mug by its body with the whole hand";
const char kPromptB[] = "grasp the mug by the handle";

struct Fixture {
  std::unique_ptr<GraspGenerator> gen;
  torch::Tensor geometry;  // [M, D]
};

Fixture& Get(const std::string& preset) {
  static std::map<std::string, Fixture> cache;
  auto it = cache.find(preset);
  if (it != cache.end()) return it->second;
  auto config = *ModelConfig::Preset(preset);
  auto gen = *GraspGenerator::Create(config, Tokenizer::Build({kPromptA, kPromptB}),
                                     StateStats::Identity());
  {  // non-zero weights so no arithmetic is trivially skipped
    torch::NoGradGuard no_grad;
    for (auto& p : gen->dit().parameters()) p.add_(torch::randn_like(p) * 0.02);
  }
  // Real geometry tokens (whatever the encoder's token layout is) of a random cloud.
  torch::Tensor geometry = *gen->GeometryTokens(torch::randn({config.point.num_points, 3}) * 0.05);
  Fixture f{std::move(gen), geometry};
  return cache.emplace(preset, std::move(f)).first->second;
}

std::vector<int> Prompts() {
  std::vector<int> p(kBatch, 0);
  for (int i = kBatch / 2; i < kBatch; ++i) p[i] = 1;
  return p;
}

void BM_Forward(benchmark::State& state, std::string preset, std::string mode) {
  ConfigureCpuRuntime(Threads());
  Fixture& f = Get(preset);
  torch::NoGradGuard no_grad;
  auto x = torch::randn({kBatch, kStateDim});
  auto prompts = Prompts();
  auto memory = *f.gen->PrepareMemoryFromTokens(f.geometry, {kPromptA, kPromptB});
  torch::Tensor valid;
  auto text = *f.gen->EncodeTexts({kPromptA, kPromptB}, &valid);
  auto rows = torch::tensor(std::vector<int64_t>(prompts.begin(), prompts.end()), torch::kLong);
  auto row_text = text.index_select(0, rows);
  auto row_valid = valid.index_select(0, rows);
  auto no_drop = torch::zeros({kBatch}, torch::kBool);
  auto t = torch::full({kBatch}, 0.5f);
  auto obj = torch::zeros({kBatch}, torch::kLong);
  auto geo = f.geometry.unsqueeze(0);
  for (auto _ : state) {
    if (mode == "cached") {
      auto v = *f.gen->Velocity(x, 0.5f, *memory, prompts);
      benchmark::DoNotOptimize(v.velocity.data_ptr());
    } else if (mode == "uncached") {
      auto m = *f.gen->PrepareMemoryFromTokens(f.geometry, {kPromptA, kPromptB});
      auto v = *f.gen->Velocity(x, 0.5f, *m, prompts);
      benchmark::DoNotOptimize(v.velocity.data_ptr());
    } else {
      auto v = f.gen->dit().forward(x, t, row_text, row_valid, no_drop, geo, obj);
      benchmark::DoNotOptimize(v.velocity.data_ptr());
    }
  }
  state.counters["params_M"] = f.gen->NumParameters() / 1e6;
  state.counters["memory_tokens"] = memory->prompts[0].length;
  state.counters["rows"] = kBatch;
}

void BM_GeometryEncoder(benchmark::State& state, std::string preset) {
  ConfigureCpuRuntime(Threads());
  Fixture& f = Get(preset);
  auto points = torch::randn({f.gen->config().point.num_points, 3}) * 0.05;
  for (auto _ : state) {
    auto tokens = *f.gen->GeometryTokens(points);
    benchmark::DoNotOptimize(tokens.data_ptr());
  }
  state.counters["encoder_params_M"] = f.gen->NumEncoderParameters() / 1e6;
}

}  // namespace
}  // namespace negrasp::model

int main(int argc, char** argv) {
  using negrasp::model::BM_Forward;
  for (std::string preset : {"tiny", "small", "paper"}) {
    for (std::string mode : {"cached", "uncached", "per_row"}) {
      if (preset == "paper" && mode == "per_row") continue;
      auto* b = benchmark::RegisterBenchmark(("Forward/" + preset + "/" + mode).c_str(), BM_Forward,
                                             preset, mode);
      b->Unit(benchmark::kMillisecond)->MinTime(preset == "paper" ? 2.0 : 1.0);
    }
    benchmark::RegisterBenchmark(("GeometryEncoder/" + preset).c_str(),
                                 negrasp::model::BM_GeometryEncoder, preset)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
