// Training throughput (optimiser steps per second, 2 threads) of the tiny and small presets at
// their preset batch sizes, on a synthetic dataset (tools/train/synthetic_dataset.h) with frozen
// geometry tokens cached as in a real run.
//
//   build-model/bench/train_bench

#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <cstdlib>

#include "common/model/cpu_runtime.h"
#include "common/model/model_config.h"
#include "tools/train/synthetic_dataset.h"
#include "tools/train/trainer.h"

namespace negrasp::train {
namespace {

void BM_TrainStep(benchmark::State& state, std::string preset) {
  // NEGRASP_BENCH_THREADS overrides the 2 threads (see model_bench.cc).
  const char* env = std::getenv("NEGRASP_BENCH_THREADS");
  negrasp::model::ConfigureCpuRuntime(env ? std::atoi(env) : 2);
  auto model = *model::ModelConfig::Preset(preset);
  auto train = *model::TrainConfig::Preset(preset);
  static const dataset::Dataset data = MakeSyntheticDataset(48, 4, 1024);
  auto trainer = *Trainer::Create(data, model, train, "", false);
  if (!trainer->CacheGeometry().ok()) state.SkipWithError("geometry");
  uint64_t seed = 0;
  for (auto _ : state) {
    auto batch = trainer->MakeBatch(false, train.batch_size, ++seed);
    auto loss = trainer->Step(*batch, seed);
    benchmark::DoNotOptimize(loss->total);
  }
  state.SetItemsProcessed(state.iterations());  // items/s = steps/s
  state.counters["batch"] = train.batch_size;
  state.counters["params_M"] = trainer->generator().NumParameters() / 1e6;
}

}  // namespace
}  // namespace negrasp::train

int main(int argc, char** argv) {
  for (std::string preset : {"tiny", "small"}) {
    benchmark::RegisterBenchmark(("TrainStep/" + preset).c_str(), negrasp::train::BM_TrainStep,
                                 preset)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(3.0);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
