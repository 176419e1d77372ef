// Parse latency of the rule backend (the default and the fallback) and of one LLM round trip
// through the HTTP client against a loopback scripted server (client and validation overhead,
// no model time).

#include <benchmark/benchmark.h>

#include "services/parser/instruction_parser.h"
#include "services/parser/rule_parser.h"
#include "services/parser/scripted_http_server.h"

namespace negrasp::parser {
namespace {

const std::vector<std::pair<std::string, std::string>>& Cases() {
  static const auto* const k = new std::vector<std::pair<std::string, std::string>>{
      {"mug", "Grasp the mug by the body but never touch the handle."},
      {"teapot", "Avoid the spout and the lid, grasp the handle."},
      {"headphones", "Hold the headphones by the headband, never touch the left ear cup."},
      {"knife", "Keep your fingers off the blade (it is sharp), and hold the handle."},
      {"backpack", "Grab the backpack by the strap, never the zipper."},
      {"kettle", "Pick up the kettle by the handle; the spout and the lid are both off-limits."}};
  return *k;
}

void BM_RuleParse(benchmark::State& state) {
  RuleParser rules;
  size_t i = 0;
  for (auto _ : state) {
    const auto& [category, text] = Cases()[i++ % Cases().size()];
    benchmark::DoNotOptimize(rules.Parse(category, text));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RuleParse);

void BM_LlmRoundTripLoopback(benchmark::State& state) {
  auto server = testing::ScriptedHttpServer::Start();
  if (!server.ok()) {
    state.SkipWithError("no loopback server");
    return;
  }
  ParserOptions options;
  options.default_backend = "llm";
  LlmParserOptions llm;
  llm.client.base_url = (*server)->base_url();
  llm.cache_capacity = 0;  // every iteration goes over HTTP.
  options.llm = llm;
  auto parser = InstructionParser::Create(options, nullptr);
  const std::string reply = testing::ChatCompletionBody(
      R"({"positive_instruction": "Grasp the mug by the body.", "parts": [)"
      R"({"name": "mug_body", "forbidden": false}, {"name": "mug_handle", "forbidden": true}]})");
  for (auto _ : state) {
    state.PauseTiming();
    (*server)->Enqueue({200, reply});
    state.ResumeTiming();
    auto r = (*parser)->Parse("mug", "Grasp the mug by the body but never touch the handle.");
    if (!r.ok() || r->backend != "llm") state.SkipWithError("llm path failed");
  }
}
BENCHMARK(BM_LlmRoundTripLoopback)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace negrasp::parser

BENCHMARK_MAIN();
