// Cost of building and sampling procedural objects, per category.
//   build-x/bench/objects_bench --benchmark_filter=Sample
#include <benchmark/benchmark.h>

#include "common/objects/objects.h"
#include "common/ontology/ontology.h"

namespace negrasp::objects {
namespace {

void BM_MakeObject(benchmark::State& state) {
  const std::string name = ontology::Categories()[state.range(0)].name;
  state.SetLabel(name);
  uint64_t seed = 0;
  for (auto _ : state) {
    auto o = MakeObject(name, seed++);
    benchmark::DoNotOptimize(o);
  }
}
BENCHMARK(BM_MakeObject)->DenseRange(0, 20)->Unit(benchmark::kMillisecond);

// 2048 points (dataset::kDefaultPointsPerObject), with the buried-sample filter.
void BM_SampleObjectPoints(benchmark::State& state) {
  const std::string name = ontology::Categories()[state.range(0)].name;
  state.SetLabel(name);
  const ObjectInstance o = *MakeObject(name, 1);
  uint64_t seed = 0;
  for (auto _ : state) {
    auto cloud = SampleObjectPoints(o, 2048, seed++);
    benchmark::DoNotOptimize(cloud);
  }
}
BENCHMARK(BM_SampleObjectPoints)->DenseRange(0, 20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace negrasp::objects

BENCHMARK_MAIN();
