// negrasp-eval: the NegGrasp evaluation through the gateway, and the paper-style report.
//
//   negrasp-eval run   --dataset=data/small --target=127.0.0.1:7000 --out=out/eval
//                      [--methods=single,bon,cfg,smc,full] [--sweeps] [--limit=0] [--validate]
//                      [--seeds=1,2,3]
//   negrasp-eval score --dataset=data/small --out=out/eval [--seeds=1,2,3] [--min_cell_cases=30]
//   negrasp-eval run   ... --shard=i --num_shards=n --out=out/shards/shard-i
//   negrasp-eval merge --dataset=data/small --inputs=out/shards --out=out/eval
//
// run writes out/predictions/<method>.jsonl (one JSON line per case) and out/shard.json (what
// was run, on which cases); score recomputes every table from those files: out/results.json,
// out/report.md and out/*.png. A method is a mode with optional knobs: "full", "full@N=32",
// "full@w=8", "full@eta=0.3", "full@R=5+15", "full@margin=5" (the final selection's margin m,
// mm). With --num_shards=n, run evaluates only the cases at positions k = shard (mod n) of the
// case list (eval_shards.h); merge checks that its inputs are the n shards of one evaluation,
// writes the prediction files a single run would have written and scores them: the same
// results.json and report.md as one run over every case. merge takes methods, seeds, split,
// limit and validation from the shards.
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/rpc/client.h"
#include "common/rpc/files.h"
#include "negrasp/v1/gateway.grpc.pb.h"
#include "nlohmann/json.hpp"
#include "tools/eval/eval_candidates.h"
#include "tools/eval/eval_cases.h"
#include "tools/eval/eval_merge.h"
#include "tools/eval/eval_methods.h"
#include "tools/eval/eval_plots.h"
#include "tools/eval/eval_report.h"
#include "tools/eval/eval_scoring.h"
#include "tools/eval/eval_shards.h"
#include "tools/eval/eval_stats.h"
#include "tools/eval/eval_tables.h"

ABSL_FLAG(std::string, dataset, "data/small", "Dataset directory (negrasp-gen-dataset output)");
ABSL_FLAG(std::string, target, "127.0.0.1:7000", "Gateway address");
ABSL_FLAG(std::string, out, "out/eval", "Output directory");
ABSL_FLAG(std::string, methods, "single,bon,cfg,smc,full,full@refine=off",
          "Methods to run or score: a mode, optionally @knob=value;... with knobs N, S, w, eta, "
          "lambda, margin, gate, tau, delta (mm), window (lo+hi), R (steps joined by +), refine "
          "(on|off), refine_steps, refine_k");
ABSL_FLAG(bool, physics_checked_selection, false,
          "Ask the gateway to validate the refined candidates in order and return the first "
          "stable one (needs --validate)");
ABSL_FLAG(std::string, candidates_physics, "",
          "run: a physics service address; when set, every refined candidate of each response is "
          "validated there too and written to candidates/<method>.jsonl with the measures the "
          "final selection saw (for choosing selection rules on the train split)");
ABSL_FLAG(bool, sweeps, false,
          "Add the paper's sweep tables (Table 3: R, w; Table 5: N, lambda, eta, gate, window, "
          "tau, delta) and the churn equivalence check to --methods (tools/eval/eval_tables.h)");
ABSL_FLAG(bool, resume, false,
          "run: skip a method and seed whose predictions file already answers every case of "
          "this run (a long run killed part way goes on where it stopped)");
ABSL_FLAG(int, limit, 0, "Evaluate at most this many cases, evenly spread (0 = all)");
ABSL_FLAG(std::string, split, "test",
          "Split to evaluate: test (every reported figure) or train (choosing settings)");
ABSL_FLAG(int, concurrency, 4, "Requests in flight");
ABSL_FLAG(bool, validate, true, "Physics validation of every grasp (Stable, TSR)");
ABSL_FLAG(double, timeout_s, 600, "Deadline per request");
ABSL_FLAG(int, bootstrap, 10000, "Bootstrap resamples B");
ABSL_FLAG(std::string, baseline, "bon", "Method the bootstrap differences are taken against");
ABSL_FLAG(int, min_cell_cases, negrasp::eval::kMinCellCases,
          "Cell-size floor of the macro averages: smaller cells are pooled per category, and "
          "dropped from the macro averages when the pool is still smaller (0 keeps every cell)");
ABSL_FLAG(std::string, seeds, "1",
          "Seeds to run or score, comma-separated (e.g. 1,2,3): seed k sends request seed "
          "1 + case id + (k - 1) * 1000003; seed 1 writes predictions/<method>.jsonl, seed k "
          "predictions/<method>.seed<k>.jsonl. The first seed listed makes the tables; with "
          "several, the report adds the mean and σ of macro Viol, CSR and TSR over seeds");

ABSL_FLAG(int, shard, 0,
          "run: this process's shard, 0..num_shards-1 (a Kubernetes Indexed Job passes "
          "$(JOB_COMPLETION_INDEX)); it evaluates the cases at positions shard mod num_shards");
ABSL_FLAG(std::string, ca, "", "PEM CA to verify a TLS gateway (empty = plaintext)");
ABSL_FLAG(std::string, token_file, "", "File holding a bearer token for the gateway");
ABSL_FLAG(int, num_shards, 1, "run: how many shards the case list is split into");
ABSL_FLAG(std::string, inputs, "",
          "merge: comma-separated shard outputs (folders holding shard.json), or folders whose "
          "subfolders are the shards");

namespace {

using namespace negrasp;
namespace fs = std::filesystem;

std::vector<std::string> Methods() {
  std::vector<std::string> m = absl::StrSplit(absl::GetFlag(FLAGS_methods), ',', absl::SkipEmpty());
  if (absl::GetFlag(FLAGS_sweeps)) {
    for (const std::string& s : eval::SweepMethods()) {
      if (std::find(m.begin(), m.end(), s) == m.end()) m.push_back(s);
    }
  }
  return m;
}

// Request seeds of different run seeds never meet: the stride exceeds any split's case count.
constexpr uint64_t kSeedStride = 1000003;

absl::StatusOr<std::vector<int>> Seeds() {
  std::vector<int> seeds;
  for (absl::string_view s : absl::StrSplit(absl::GetFlag(FLAGS_seeds), ',', absl::SkipEmpty())) {
    int seed = 0;
    if (!absl::SimpleAtoi(s, &seed) || seed < 1) {
      return absl::InvalidArgumentError(
          absl::StrCat("--seeds: '", s, "' is not a positive integer"));
    }
    seeds.push_back(seed);
  }
  if (seeds.empty()) return absl::InvalidArgumentError("--seeds: empty");
  return seeds;
}

// What this invocation evaluates, for the shard manifest: the flags that change a prediction.
absl::StatusOr<eval::RunConfig> CurrentConfig(const std::vector<int>& seeds, int cases_total) {
  eval::RunConfig c;
  absl::StatusOr<std::string> fingerprint = eval::DatasetFingerprint(absl::GetFlag(FLAGS_dataset));
  if (!fingerprint.ok()) return fingerprint.status();
  c.dataset_fingerprint = *fingerprint;
  c.split = absl::GetFlag(FLAGS_split);
  c.limit = absl::GetFlag(FLAGS_limit);
  c.methods = Methods();
  c.seeds = seeds;
  c.validate = absl::GetFlag(FLAGS_validate);
  c.physics_checked_selection = absl::GetFlag(FLAGS_physics_checked_selection);
  c.cases_total = cases_total;
  return c;
}

// The gateway this run asks, the physics service that validates the candidates (null without
// --candidates_physics) and the bearer token (empty without --token_file).
struct Clients {
  std::unique_ptr<v1::GraspGateway::Stub> gateway;
  std::unique_ptr<v1::PhysicsValidator::Stub> physics;
  std::string token;
};

// The clients from --target, --ca, --token_file and --candidates_physics; the error is the line
// to print.
absl::StatusOr<Clients> MakeClients() {
  rpc::ChannelOptions channel_options;
  channel_options.ca_file = absl::GetFlag(FLAGS_ca);
  Clients clients;
  if (const std::string path = absl::GetFlag(FLAGS_token_file); !path.empty()) {
    absl::StatusOr<std::string> read = rpc::ReadBearerToken(path);
    if (!read.ok()) return read.status();
    clients.token = *read;
  }
  absl::StatusOr<std::shared_ptr<grpc::Channel>> channel =
      rpc::MakeChannel(absl::GetFlag(FLAGS_target), channel_options);
  if (!channel.ok()) {
    return absl::Status(channel.status().code(),
                        absl::StrCat("negrasp-eval: --ca: ", channel.status().message()));
  }
  clients.gateway = v1::GraspGateway::NewStub(*channel);
  if (const std::string target = absl::GetFlag(FLAGS_candidates_physics); !target.empty()) {
    absl::StatusOr<std::shared_ptr<grpc::Channel>> physics_channel =
        rpc::MakeChannel(target, channel_options);
    if (!physics_channel.ok()) {
      return absl::Status(physics_channel.status().code(),
                          absl::StrCat("negrasp-eval: --candidates_physics: ",
                                       physics_channel.status().ToString()));
    }
    clients.physics = v1::PhysicsValidator::NewStub(*physics_channel);
  }
  return clients;
}

// The object model of every object the cases ask about, indexed by object (the others empty).
absl::StatusOr<std::vector<v1::ObjectModel>> CaseObjects(const dataset::Dataset& data,
                                                         const std::vector<eval::EvalCase>& cases) {
  std::vector<v1::ObjectModel> objects(data.objects.size());
  std::vector<bool> have(data.objects.size(), false);
  for (const auto& c : cases) {
    if (have[c.object]) continue;
    absl::StatusOr<v1::ObjectModel> o = eval::ObjectForCase(data, c);
    if (!o.ok()) return o.status();
    objects[c.object] = *o;
    have[c.object] = true;
  }
  return objects;
}

// --resume: whether the predictions file of `method` under `seed` answers every case.
bool AlreadyAnswered(const fs::path& out, const std::string& method, int seed,
                     const std::vector<eval::EvalCase>& cases) {
  auto done = eval::ReadPredictions(eval::PredictionFile(out.string(), method, seed));
  std::set<int> answered;
  if (done.ok()) {
    for (const eval::Prediction& p : *done) {
      if (p.code == 0) answered.insert(p.case_id);
    }
  }
  return std::all_of(cases.begin(), cases.end(),
                     [&](const eval::EvalCase& c) { return answered.count(c.id) > 0; });
}

// One method under one seed, as the run sends it for every case.
struct MethodSeed {
  std::string method;
  int seed = 1;
  v1::SteeringConfig config;
};

// Case `c` of `run`: its prediction, and with clients.physics its candidates line into
// *candidate_row.
eval::Prediction SendCase(const Clients& clients, const MethodSeed& run,
                          const v1::ObjectModel& object, const eval::EvalCase& c,
                          std::string* candidate_row) {
  v1::GraspRequest request;
  request.set_request_id(absl::StrCat(eval::MethodFileName(run.method), "-", c.id));
  *request.mutable_object() = object;
  request.set_instruction(c.instruction);
  *request.mutable_steering() = run.config;
  request.mutable_steering()->set_seed(1 + c.id + (run.seed - 1) * kSeedStride);
  request.set_validate(absl::GetFlag(FLAGS_validate));
  request.set_physics_checked_selection(absl::GetFlag(FLAGS_physics_checked_selection));
  // Every particle, for the particle-level columns (scores::CaseScore).
  request.set_return_all_particles(true);
  grpc::ClientContext ctx;
  if (!clients.token.empty()) ctx.AddMetadata("authorization", "Bearer " + clients.token);
  ctx.set_deadline(
      std::chrono::system_clock::now() +
      std::chrono::milliseconds(static_cast<int64_t>(absl::GetFlag(FLAGS_timeout_s) * 1000)));
  v1::GraspResponse response;
  const auto s0 = std::chrono::steady_clock::now();
  grpc::Status s = clients.gateway->Grasp(&ctx, request, &response);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
  eval::Prediction prediction =
      eval::FromResponse(c.id, response, s.error_code(), s.error_message(), dt);
  if (clients.physics && s.ok()) {
    absl::StatusOr<nlohmann::json> row = eval::ValidateCandidates(
        *clients.physics, object, response, absl::GetFlag(FLAGS_timeout_s));
    nlohmann::json line = row.ok() ? *row : nlohmann::json{{"error", row.status().ToString()}};
    line["case"] = c.id;
    *candidate_row = line.dump();
  }
  return prediction;
}

// What one method under one seed gave: a prediction per case, a candidates line per case (empty
// where none) and the wall time of the whole.
struct MethodResult {
  std::vector<eval::Prediction> rows;
  std::vector<std::string> candidate_rows;
  double wall_s = 0;
};

// Every case of `run` through --concurrency workers, with the progress on stderr.
MethodResult SendCases(const Clients& clients, const MethodSeed& run,
                       const std::vector<v1::ObjectModel>& objects,
                       const std::vector<eval::EvalCase>& cases) {
  MethodResult result;
  result.rows.resize(cases.size());
  result.candidate_rows.resize(cases.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (size_t i = next++; i < cases.size(); i = next++) {
      const eval::EvalCase& c = cases[i];
      result.rows[i] = SendCase(clients, run, objects[c.object], c, &result.candidate_rows[i]);
      const int n = ++done;
      if (n % 10 == 0 || n == static_cast<int>(cases.size())) {
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cerr << absl::StrFormat("\r[%s seed %d] %d/%zu cases  %.1f s  ETA %.0f s   ",
                                     run.method, run.seed, n, cases.size(), el,
                                     el / n * (cases.size() - n));
      }
    }
  };
  std::vector<std::thread> threads;
  for (int w = 0; w < std::max(1, absl::GetFlag(FLAGS_concurrency)); ++w) {
    threads.emplace_back(worker);
  }
  for (auto& t : threads) t.join();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "\n";
  return result;
}

// The candidates file (with --candidates_physics), then the predictions file of `run`.
absl::Status WriteMethodResult(const fs::path& out, const MethodSeed& run, bool with_candidates,
                               const MethodResult& result) {
  const std::string predictions = eval::PredictionFile(out.string(), run.method, run.seed);
  if (with_candidates) {
    fs::create_directories(out / "candidates");
    std::ofstream candidates_out(out / "candidates" / fs::path(predictions).filename());
    for (const std::string& line : result.candidate_rows) {
      if (!line.empty()) candidates_out << line << "\n";
    }
  }
  return eval::WritePredictions(predictions, result.rows);
}

// Timings of earlier runs into the same folder stay (run-tables.sh runs in several calls).
nlohmann::json EarlierTiming(const fs::path& out) {
  if (std::ifstream in(out / "run_timing.json"); in) {
    nlohmann::json earlier = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (earlier.is_object()) return earlier;
  }
  return nlohmann::json::object();
}

// Every method under every seed over `cases`, each into its predictions file, then
// run_timing.json; the models that answered into *models. Returns the exit code.
int RunMethods(const fs::path& out, const Clients& clients,
               const std::vector<v1::ObjectModel>& objects,
               const std::vector<eval::EvalCase>& cases, const std::vector<int>& seeds,
               std::set<std::string>* models) {
  nlohmann::json timing = EarlierTiming(out);
  // Every method under the first seed, then under the next, and so on.
  for (int seed : seeds) {
    for (const std::string& method : Methods()) {
      absl::StatusOr<v1::SteeringConfig> config = eval::MethodConfig(method);
      if (!config.ok()) {
        std::cerr << config.status() << "\n";
        return 2;
      }
      if (absl::GetFlag(FLAGS_resume) && AlreadyAnswered(out, method, seed, cases)) {
        std::cerr << "negrasp-eval: " << method << " seed " << seed << " already answered, "
                  << "skipped (--resume)\n";
        continue;
      }
      const MethodSeed run{method, seed, *config};
      const MethodResult result = SendCases(clients, run, objects, cases);
      timing[seed == 1 ? method : absl::StrCat(method, " seed ", seed)] = {
          {"wall_s", result.wall_s}, {"cases", cases.size()}};
      absl::Status w = WriteMethodResult(out, run, clients.physics != nullptr, result);
      if (!w.ok()) {
        std::cerr << w << "\n";
        return 1;
      }
      for (const eval::Prediction& p : result.rows) {
        if (!p.model.empty()) models->insert(p.model);
      }
    }
  }
  std::ofstream(out / "run_timing.json") << timing.dump(2) << "\n";
  return 0;
}

// run: this shard's cases under every method and seed, then shard.json (eval_shards.h).
int Run(const dataset::Dataset& data, const std::vector<eval::EvalCase>& all_cases) {
  const fs::path out = absl::GetFlag(FLAGS_out);
  eval::ShardManifest manifest;
  manifest.shard = absl::GetFlag(FLAGS_shard);
  manifest.num_shards = absl::GetFlag(FLAGS_num_shards);
  absl::StatusOr<std::vector<eval::EvalCase>> shard_cases =
      eval::ShardCases(all_cases, manifest.shard, manifest.num_shards);
  if (!shard_cases.ok()) {
    std::cerr << shard_cases.status() << "\n";
    return 2;
  }
  const std::vector<eval::EvalCase>& cases = *shard_cases;
  if (manifest.num_shards > 1) {
    std::cerr << "negrasp-eval: shard " << manifest.shard << " of " << manifest.num_shards << ": "
              << cases.size() << " cases\n";
  }
  fs::create_directories(out / "predictions");
  absl::StatusOr<Clients> clients = MakeClients();
  if (!clients.ok()) {
    std::cerr << clients.status().message() << "\n";
    return 2;
  }
  absl::StatusOr<std::vector<v1::ObjectModel>> objects = CaseObjects(data, cases);
  if (!objects.ok()) {
    std::cerr << objects.status() << "\n";
    return 1;
  }
  absl::StatusOr<std::vector<int>> seeds = Seeds();
  if (!seeds.ok()) {
    std::cerr << seeds.status() << "\n";
    return 2;
  }
  absl::StatusOr<eval::RunConfig> run_config = CurrentConfig(*seeds, all_cases.size());
  if (!run_config.ok()) {
    std::cerr << run_config.status() << "\n";
    return 1;
  }
  manifest.config = *run_config;
  manifest.case_ids = eval::CaseIds(cases);
  std::set<std::string> models;
  if (const int rc = RunMethods(out, *clients, *objects, cases, *seeds, &models); rc != 0) {
    return rc;
  }
  manifest.models.assign(models.begin(), models.end());
  if (absl::Status w = eval::WriteShardManifest(out.string(), manifest); !w.ok()) {
    std::cerr << w << "\n";
    return 1;
  }
  return 0;
}

// Every method's predictions under every seed into *preds; a method without the first seed's
// is left out. Returns the methods kept, in --methods order.
std::vector<std::string> ReadPredictionTable(const fs::path& out, const std::vector<int>& seeds,
                                             eval::PredictionTable* preds) {
  std::vector<std::string> methods;
  for (const std::string& method : Methods()) {
    for (int seed : seeds) {
      auto rows = eval::ReadPredictions(eval::PredictionFile(out.string(), method, seed));
      if (!rows.ok()) {
        std::cerr << "skipping " << method << " seed " << seed << ": " << rows.status() << "\n";
        continue;
      }
      for (auto& p : *rows) (*preds)[method][seed][p.case_id] = p;
    }
    if ((*preds)[method].count(seeds.front())) {
      methods.push_back(method);
    } else {
      preds->erase(method);
    }
  }
  return methods;
}

// score: eval_scoring.h, then eval_report.h, then the figures (eval_plots.h).
int Score(const dataset::Dataset& data, const std::vector<eval::EvalCase>& cases) {
  const fs::path out = absl::GetFlag(FLAGS_out);
  absl::StatusOr<std::vector<int>> seeds = Seeds();
  if (!seeds.ok()) {
    std::cerr << seeds.status() << "\n";
    return 2;
  }
  eval::PredictionTable preds;
  const std::vector<std::string> methods = ReadPredictionTable(out, *seeds, &preds);
  if (methods.empty()) {
    std::cerr << "no predictions under " << out << "\n";
    return 1;
  }
  const eval::ScoredRun run =
      eval::ScoreRun(data, cases, preds, methods, *seeds, absl::GetFlag(FLAGS_min_cell_cases));
  if (run.plan.macro_cells == 0) {
    std::cerr << "negrasp-eval: every cell is under the floor of " << run.plan.min_cases
              << " cases: no macro average (lower --min_cell_cases to see one)\n";
  }
  eval::ReportOptions options;
  options.split = absl::GetFlag(FLAGS_split);
  options.baseline = absl::GetFlag(FLAGS_baseline);
  options.bootstrap_resamples = absl::GetFlag(FLAGS_bootstrap);
  const eval::Report report = eval::MakeReport(run, options);
  // The figures are drawn from these two files.
  std::ofstream(out / "results.json") << report.results.dump(2) << "\n";
  std::ofstream(out / "report.md") << report.markdown;
  // Full steering per cell for the per-cell plot (the last method when full was not run).
  const bool has_full = std::find(methods.begin(), methods.end(), "full") != methods.end();
  std::string md = report.markdown;
  if (auto figures = eval::WritePlots(out.string(), has_full ? "full" : methods.back());
      figures.ok()) {
    md += *figures;
    std::ofstream(out / "report.md") << md;
  } else {
    std::cerr << "negrasp-eval: no figures: " << figures.status() << "\n";
  }
  std::cout << md;
  return 0;
}

// merge: eval_merge.h, then scored as the shards ran: their methods, seeds, split, limit and
// validation, not this command's flags.
int Merge(const dataset::Dataset& data) {
  absl::StatusOr<eval::MergedRun> merged =
      eval::MergeShards(data, absl::GetFlag(FLAGS_dataset),
                        absl::StrSplit(absl::GetFlag(FLAGS_inputs), ',', absl::SkipEmpty()),
                        absl::GetFlag(FLAGS_out));
  if (!merged.ok()) {
    std::cerr << "negrasp-eval merge: " << merged.status() << "\n";
    return merged.status().code() == absl::StatusCode::kInvalidArgument ? 2 : 1;
  }
  const eval::RunConfig& config = merged->config;
  absl::SetFlag(&FLAGS_methods, absl::StrJoin(config.methods, ","));
  absl::SetFlag(&FLAGS_sweeps, false);
  absl::SetFlag(&FLAGS_seeds, absl::StrJoin(config.seeds, ","));
  absl::SetFlag(&FLAGS_split, config.split);
  absl::SetFlag(&FLAGS_limit, config.limit);
  absl::SetFlag(&FLAGS_validate, config.validate);
  absl::SetFlag(&FLAGS_physics_checked_selection, config.physics_checked_selection);
  std::cerr << "negrasp-eval merge: " << merged->num_shards << " shards, " << merged->cases.size()
            << " cases\n";
  return Score(data, merged->cases);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args = absl::ParseCommandLine(argc, argv);
  if (args.size() < 2) {
    std::cerr << "usage: negrasp-eval run|score|all|merge [--flags]\n";
    return 2;
  }
  auto data = dataset::Dataset::Load(absl::GetFlag(FLAGS_dataset));
  if (!data.ok()) {
    std::cerr << "negrasp-eval: " << data.status() << "\n";
    return 1;
  }
  const std::string command = args[1];
  if (command == "merge") return Merge(*data);
  absl::StatusOr<dataset::Split> split = dataset::ParseSplit(absl::GetFlag(FLAGS_split));
  if (!split.ok()) {
    std::cerr << split.status() << "\n";
    return 2;
  }
  const auto cases = eval::TestCases(*data, absl::GetFlag(FLAGS_limit), *split);
  std::cerr << "negrasp-eval: " << cases.size() << " " << absl::GetFlag(FLAGS_split) << " cases\n";
  if (command == "run") return Run(*data, cases);
  if (command == "score") return Score(*data, cases);
  if (command == "all") {
    if (absl::GetFlag(FLAGS_num_shards) > 1) {
      std::cerr << "negrasp-eval all: a shard is scored with the others: run each shard, then "
                   "merge\n";
      return 2;
    }
    const int rc = Run(*data, cases);
    return rc != 0 ? rc : Score(*data, cases);
  }
  std::cerr << "unknown command " << command << "\n";
  return 2;
}
