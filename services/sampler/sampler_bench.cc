// sampler_bench: figures for the steered sampler (issue: steered particle sampler, "Benchmarks").
//
// Prints, on the configured number of intra-op threads (default 2):
//  1. the machine's fp32 matmul rate (1024^3 torch::mm), measured in the same run;
//  2. per-request latency p50/p90 for the tiny, small and paper models, N 16, S 25, in every
//     mode, with the request's FLOPs (analytic, from the model's shape and the rows the sampler
//     actually evaluated), the achieved GFLOP/s and p50 / (FLOPs / matmul rate), the docs/design.md
//     Targets ratio (<= 1.5 for small, full);
//  3. throughput at concurrency 1, 2, 4, 8 with and without cross-request batching (small, full);
//  4. the cost of test-time refinement (small, full): p50 with refinement off and on, requests
//     interleaved in one run, against the target of at most +30 % (exit status 3 when missed);
//  5. with --op_profile=K: where the time of one `full` request (small) goes, as the service's
//     stage timings and a per-op table from the libtorch autograd profiler over K requests
//     (docs/results/sampler-profile/README.md).
// The small model is the shipped checkpoint (models/small) when present, otherwise an untrained
// one of the same shape (the arithmetic is the same; the untrained velocity is zero).
//
//   sampler_bench [--threads=2] [--requests=6] [--paper_requests=1] [--model_dir=models/small]
#include <torch/csrc/autograd/profiler_legacy.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "common/convert/convert.h"
#include "common/model/cpu_runtime.h"
#include "common/model/grasp_generator.h"
#include "common/objects/objects.h"
#include "services/sampler/sampler_service.h"
#include "services/sampler/velocity_batcher.h"

ABSL_FLAG(int, threads, 2, "intra-op threads");
ABSL_FLAG(int, requests, 6, "requests per (model, mode) for tiny and small");
ABSL_FLAG(int, paper_requests, 1, "requests per mode for the paper model (slow on a CPU)");
ABSL_FLAG(std::string, model_dir, "models/small", "shipped small checkpoint");
ABSL_FLAG(std::string, models, "tiny,small,paper", "which models to run");
ABSL_FLAG(std::string, modes, "single,bon,cfg,smc,full", "which steering modes to time");
ABSL_FLAG(bool, throughput, true, "also run the throughput table");
ABSL_FLAG(std::string, prompt_b_pass, "gated", "gated | with_a (see negrasp-sampler --help)");
ABSL_FLAG(bool, refine_cost, true, "also run the refinement cost table");
ABSL_FLAG(int, refine_requests, 12, "requests per arm of the refinement cost table");
ABSL_FLAG(int, refine_steps, 0,
          "refinement steps of the cost table's 'on' arm (0 = the default, refine_config.h)");
ABSL_FLAG(int, op_profile, 0, "requests of the per-op profile of `full` (small); 0 = none");
ABSL_FLAG(bool, only_profile, false, "run only --op_profile, not the tables");

namespace {

using namespace negrasp;
using Clock = std::chrono::steady_clock;

double MatmulGflops() {
  torch::manual_seed(0);
  auto a = torch::randn({1024, 1024}), b = torch::randn({1024, 1024});
  (void)torch::mm(a, b);  // warm-up
  const int reps = 10;
  const auto t0 = Clock::now();
  for (int i = 0; i < reps; ++i) (void)torch::mm(a, b);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  return 2.0 * 1024 * 1024 * 1024 * reps / s / 1e9;
}

// Multiply-adds x 2 of one particle row through the DiT (9 tokens; memory of L tokens).
double RowFlops(const model::ModelConfig& c, int memory_tokens) {
  const double W = c.width, r = c.mlp_ratio, L = memory_tokens;
  const double per_block = (108 + 36 * r) * W * W + (324 + 36 * L) * W;
  return per_block * c.depth;
}

// Once per request and prompt: every block's memory keys and values.
double MemoryFlops(const model::ModelConfig& c, int memory_tokens) {
  return 4.0 * memory_tokens * c.width * c.width * c.depth;
}

struct Stats {
  double p50 = 0, p90 = 0, rows = 0, flops = 0;
};

v1::SampleRequest MugRequest(v1::SteeringMode mode, uint64_t seed) {
  auto mug = objects::MakeObject("mug", 3);
  geometry::PointCloud cloud = objects::SampleObjectPoints(*mug, 2048, 4);
  v1::SampleRequest r;
  convert::CloudToProto(cloud, r.mutable_points());
  r.set_prompt_a("Grasp the mug by the body.");
  r.set_prompt_b("Grasp the mug by the handle");
  for (int i = 0; i < static_cast<int>(cloud.labels.size()); ++i) {
    if (cloud.part_names[cloud.labels[i]] == "mug_handle") r.add_forbidden_indices(i);
  }
  r.mutable_steering()->set_mode(mode);
  r.mutable_steering()->set_seed(seed);
  return r;
}

// Seconds for one request; a failed request ends the benchmark.
double TimedRun(sampler::SamplerService& service, const v1::SampleRequest& request,
                v1::SampleResponse* response) {
  const auto t0 = Clock::now();
  absl::Status s = service.Run(request, nullptr, response);
  const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!s.ok()) {
    std::cerr << "request failed: " << s << "\n";
    std::exit(1);
  }
  return dt;
}

Stats Measure(sampler::SamplerService& service, const model::ModelConfig& config,
              v1::SteeringMode mode, int requests) {
  std::vector<double> latency;
  double rows = 0;
  const int memory_tokens = config.point.num_patches + config.text.max_tokens;
  for (int i = 0; i < requests + 1; ++i) {
    v1::SampleRequest request = MugRequest(mode, 100 + i);
    v1::SampleResponse response;
    const double dt = TimedRun(service, request, &response);
    if (i == 0) continue;  // warm-up
    latency.push_back(dt);
    const auto& d = response.diagnostics();
    // Prompt A runs every particle at every step (unique_particles has one entry per step);
    // prompt B runs the gated rows (prompt_b_rows); one more pass reads the final link logits.
    const int rows_a = response.particles_size() * d.unique_particles_size();
    rows += rows_a + d.prompt_b_rows() + response.particles_size();
  }
  std::sort(latency.begin(), latency.end());
  Stats st;
  st.p50 = latency[latency.size() / 2];
  st.p90 = latency[std::min(latency.size() - 1, static_cast<size_t>(0.9 * latency.size()))];
  st.rows = rows / requests;
  const int prompts = mode == v1::STEERING_MODE_BON || mode == v1::STEERING_MODE_SINGLE ? 1 : 2;
  st.flops =
      st.rows * RowFlops(config, memory_tokens) + prompts * MemoryFlops(config, memory_tokens);
  return st;
}

std::unique_ptr<model::GraspGenerator> MakeGenerator(const std::string& preset) {
  if (preset == "small") {
    auto loaded = model::GraspGenerator::Load(absl::GetFlag(FLAGS_model_dir));
    if (loaded.ok()) {
      std::cout << "small: shipped checkpoint " << absl::GetFlag(FLAGS_model_dir) << "\n";
      return std::move(*loaded);
    }
    std::cout << "small: no checkpoint (" << loaded.status()
              << "), untrained model of the same shape\n";
  }
  auto config = model::ModelConfig::Preset(preset);
  if (!config.ok()) {
    std::cerr << config.status() << "\n";
    std::exit(1);
  }
  model::Tokenizer tokenizer = model::Tokenizer::Build(
      {"grasp the mug by the body", "grasp the mug by the handle", "hold lift use hand over"});
  auto gen = model::GraspGenerator::Create(*config, tokenizer, model::StateStats::Identity());
  if (!gen.ok()) {
    std::cerr << gen.status() << "\n";
    std::exit(1);
  }
  return std::move(*gen);
}

// Table 4: p50 of `full` with refinement off and on, alternating requests so both arms see the
// same machine state. Returns 3 when the +30 % budget is missed.
int RefineCost() {
  constexpr double kBudgetRatio = 1.30;  // refinement adds at most 30 % to the p50 of full
  sampler::SamplerService service(nullptr, nullptr);
  sampler::BatcherOptions no_batching;
  no_batching.enabled = false;
  service.SetModel(MakeGenerator("small"), "small", no_batching);
  std::vector<double> latency[2], refine_s;
  const int n = absl::GetFlag(FLAGS_refine_requests);
  for (int i = 0; i < n + 1; ++i) {
    for (int arm = 0; arm < 2; ++arm) {
      v1::SampleRequest request = MugRequest(v1::STEERING_MODE_FULL, 900 + i);
      request.mutable_steering()->mutable_refine()->set_mode(arm == 1 ? v1::REFINE_MODE_ON
                                                                      : v1::REFINE_MODE_OFF);
      if (arm == 1 && absl::GetFlag(FLAGS_refine_steps) > 0) {
        request.mutable_steering()->mutable_refine()->set_steps(absl::GetFlag(FLAGS_refine_steps));
      }
      v1::SampleResponse response;
      const double dt = TimedRun(service, request, &response);
      if (i == 0) continue;  // warm-up
      latency[arm].push_back(dt);
      if (arm == 1) refine_s.push_back(response.diagnostics().timings().refine_s());
    }
  }
  auto p50 = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double off = p50(latency[0]), on = p50(latency[1]), refine = p50(refine_s);
  const double ratio = on / off;
  std::cout << absl::StrFormat(
      "\nrefinement cost, small, full, N 16, S 25, %d requests per arm (interleaved), %s steps\n"
      "refine  p50_ms\noff     %6.1f\non      %6.1f   (refinement stage p50 %.1f ms)\n"
      "ratio on/off %.2f, target <= %.2f: %s\n",
      n,
      absl::GetFlag(FLAGS_refine_steps) > 0 ? absl::StrCat(absl::GetFlag(FLAGS_refine_steps))
                                            : std::string("default"),
      1e3 * off, 1e3 * on, 1e3 * refine, ratio, kBudgetRatio,
      ratio <= kBudgetRatio ? "met" : "MISSED");
  return ratio <= kBudgetRatio ? 0 : 3;
}

// Sum of each op's self time (its time minus the time of the ops it called) and calls, from the
// legacy profiler's push/pop events, per thread, and the ops (or the request scope) calling it.
struct OpTotals {
  double self_us = 0;
  int64_t calls = 0;
  std::map<std::string, int64_t> callers;
};
void AccumulateOps(const torch::autograd::profiler::thread_event_lists& lists,
                   std::map<std::string, OpTotals>* totals, double* root_us) {
  using torch::autograd::profiler::EventKind;
  using torch::autograd::profiler::LegacyEvent;
  for (const auto& events : lists) {
    struct Open {
      const LegacyEvent* push;
      double child_us;
    };
    std::vector<Open> stack;
    for (const LegacyEvent& e : events) {
      if (e.kind() == EventKind::PushRange) {
        stack.push_back({&e, 0});
      } else if (e.kind() == EventKind::PopRange && !stack.empty()) {
        Open open = stack.back();
        stack.pop_back();
        const double incl = open.push->cpuElapsedUs(e);
        OpTotals& t = (*totals)[open.push->name()];
        t.self_us += incl - open.child_us;
        ++t.calls;
        if (stack.empty()) {
          *root_us += incl;
        } else {
          stack.back().child_us += incl;
          ++t.callers[stack.back().push->name()];
        }
      }
    }
  }
}

constexpr char kRequestScope[] = "request (outside torch ops)";

int OpProfile(int requests) {
  sampler::SamplerService service(nullptr, nullptr);
  sampler::BatcherOptions no_batching;
  no_batching.enabled = false;
  service.SetModel(MakeGenerator("small"), "small", no_batching);
  v1::SampleResponse warm;
  TimedRun(service, MugRequest(v1::STEERING_MODE_FULL, 700), &warm);
  // Stage timings without the profiler (it adds a fixed cost per op).
  std::map<std::string, double> stage_s;
  double total_s = 0;
  for (int i = 0; i < requests; ++i) {
    v1::SampleResponse response;
    total_s += TimedRun(service, MugRequest(v1::STEERING_MODE_FULL, 701 + i), &response);
    const auto& t = response.diagnostics().timings();
    stage_s["encode"] += t.encode_s();
    stage_s["model"] += t.model_s();
    stage_s["guidance"] += t.guidance_s();
    stage_s["distance"] += t.distance_s();
    stage_s["resample"] += t.resample_s();
    stage_s["selection"] += t.selection_s();
    stage_s["refine"] += t.refine_s();
  }
  std::cout << absl::StrFormat(
      "\nstages of `full` (small, N 16, S 25), mean of %d requests, %.1f ms each\nstage      "
      "share\n",
      requests, 1e3 * total_s / requests);
  double staged = 0;
  for (const auto& [name, s] : stage_s) {
    staged += s;
    std::cout << absl::StrFormat("%-10s %5.1f %%\n", name, 100 * s / total_s);
  }
  std::cout << absl::StrFormat("%-10s %5.1f %%\n", "other", 100 * (total_s - staged) / total_s);

  torch::autograd::profiler::enableProfilerLegacy(
      torch::profiler::impl::ProfilerConfig(torch::profiler::impl::ProfilerState::CPU));
  for (int i = 0; i < requests; ++i) {
    RECORD_USER_SCOPE(kRequestScope);
    v1::SampleResponse response;
    TimedRun(service, MugRequest(v1::STEERING_MODE_FULL, 701 + i), &response);
  }
  std::map<std::string, OpTotals> totals;
  double root_us = 0;
  AccumulateOps(torch::autograd::profiler::disableProfilerLegacy(), &totals, &root_us);
  std::vector<std::pair<std::string, OpTotals>> rows(totals.begin(), totals.end());
  std::sort(rows.begin(), rows.end(),
            [](const auto& a, const auto& b) { return a.second.self_us > b.second.self_us; });
  int64_t all_calls = 0;
  for (const auto& [name, t] : rows) all_calls += name == kRequestScope ? 0 : t.calls;
  // The profiler adds a cost to every op it records, so ops called often (select) weigh more
  // here than in an unprofiled run; perf gives the unbiased shares (the README).
  std::cout << absl::StrFormat(
      "\nops of `full` under the autograd profiler, %d requests, %.1f ms each profiled (%.1f ms "
      "unprofiled), %.0f ops per request (nested included)\n"
      "| op | calls per request | self time share (profiled) | most calls from |\n"
      "|---|---:|---:|---|\n",
      requests, 1e-3 * root_us / requests, 1e3 * total_s / requests,
      static_cast<double>(all_calls) / requests);
  for (const auto& [name, t] : rows) {
    if (t.self_us < 0.002 * root_us) continue;
    std::string caller = "(request)";
    int64_t most = 0;
    for (const auto& [c, n] : t.callers) {
      if (n > most) std::tie(caller, most) = std::tie(c, n);
    }
    std::cout << absl::StrFormat("| %s | %.0f | %.1f %% | %s |\n", name,
                                 static_cast<double>(t.calls) / requests, 100 * t.self_us / root_us,
                                 caller);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  model::ConfigureCpuRuntime(absl::GetFlag(FLAGS_threads));
  const double matmul = MatmulGflops();
  std::cout << absl::StrFormat("fp32 matmul 1024^3 on %d threads: %.1f GFLOP/s\n\n",
                               absl::GetFlag(FLAGS_threads), matmul);
  if (absl::GetFlag(FLAGS_op_profile) > 0) OpProfile(absl::GetFlag(FLAGS_op_profile));
  if (absl::GetFlag(FLAGS_only_profile)) return 0;
  const std::vector<std::pair<std::string, v1::SteeringMode>> modes = {
      {"single", v1::STEERING_MODE_SINGLE},
      {"bon", v1::STEERING_MODE_BON},
      {"cfg", v1::STEERING_MODE_CFG},
      {"smc", v1::STEERING_MODE_SMC},
      {"full", v1::STEERING_MODE_FULL}};
  std::cout << "model  params     mode    p50_ms   p90_ms   rows   GFLOP/req  GFLOP/s  "
               "p50/(FLOPs/matmul)\n";
  for (absl::string_view preset_view : absl::StrSplit(absl::GetFlag(FLAGS_models), ',')) {
    const std::string preset(preset_view);
    auto generator = MakeGenerator(preset);
    const model::ModelConfig config = generator->config();
    const int64_t params = generator->NumParameters();
    sampler::SamplerService service(nullptr, nullptr);
    sampler::BatcherOptions no_batching;
    no_batching.enabled = false;
    service.SetModel(std::move(generator), preset, no_batching,
                     absl::GetFlag(FLAGS_prompt_b_pass) == "with_a");
    const int n =
        preset == "paper" ? absl::GetFlag(FLAGS_paper_requests) : absl::GetFlag(FLAGS_requests);
    for (const auto& [name, mode] : modes) {
      if (preset == "paper" && name != "bon" && name != "full") continue;
      if (!absl::StrContains(absl::GetFlag(FLAGS_modes), name)) continue;
      Stats st = Measure(service, config, mode, n);
      const double bound_s = st.flops / (matmul * 1e9);
      std::cout << absl::StrFormat("%-6s %9.2fM %-7s %8.1f %8.1f %6.0f %10.2f %8.1f %8.2f\n",
                                   preset, params / 1e6, name, 1e3 * st.p50, 1e3 * st.p90, st.rows,
                                   st.flops / 1e9, st.flops / 1e9 / st.p50, st.p50 / bound_s);
    }
  }
  int status = 0;
  if (absl::GetFlag(FLAGS_refine_cost)) status = RefineCost();
  if (!absl::GetFlag(FLAGS_throughput)) return status;
  // Throughput with and without cross-request batching.
  std::cout << "\nthroughput, small, full, N 16, S 25\nbatching  concurrency  requests/s  "
               "mean_latency_ms\n";
  for (bool batching : {false, true}) {
    auto generator = MakeGenerator("small");
    sampler::SamplerService service(nullptr, nullptr);
    sampler::BatcherOptions options;
    options.enabled = batching;
    service.SetModel(std::move(generator), "small", options);
    for (int concurrency : {1, 2, 4, 8}) {
      const int total = std::max(4, 2 * concurrency);
      std::atomic<int> next{0};
      std::atomic<double> latency_sum{0};
      const auto t0 = Clock::now();
      std::vector<std::thread> threads;
      for (int w = 0; w < concurrency; ++w) {
        threads.emplace_back([&] {
          for (int i = next++; i < total; i = next++) {
            v1::SampleRequest request = MugRequest(v1::STEERING_MODE_FULL, 500 + i);
            v1::SampleResponse response;
            const auto s0 = Clock::now();
            (void)service.Run(request, nullptr, &response);
            const double dt = std::chrono::duration<double>(Clock::now() - s0).count();
            double cur = latency_sum.load();
            while (!latency_sum.compare_exchange_weak(cur, cur + dt)) {
            }
          }
        });
      }
      for (auto& t : threads) t.join();
      const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
      std::cout << absl::StrFormat("%-9s %11d %11.2f %16.1f\n", batching ? "on" : "off",
                                   concurrency, total / wall, 1e3 * latency_sum.load() / total);
    }
  }
  return status;
}
