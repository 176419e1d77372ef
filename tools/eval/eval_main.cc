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
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/geometry/point_kdtree.h"
#include "common/hand/hand_object.h"
#include "common/hand/pose_layout.h"
#include "common/hand/shadow_hand.h"
#include "common/scores/scores.h"
#include "common/physics/protocol.h"
#include "common/rpc/client.h"
#include "common/rpc/files.h"
#include "gateway.grpc.pb.h"
#include "nlohmann/json.hpp"
#include "tools/eval/eval_candidates.h"
#include "tools/eval/eval_cases.h"
#include "tools/eval/eval_merge.h"
#include "tools/eval/eval_methods.h"
#include "tools/eval/eval_plots.h"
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
  rpc::ChannelOptions channel_options;
  channel_options.ca_file = absl::GetFlag(FLAGS_ca);
  std::string token;
  if (const std::string path = absl::GetFlag(FLAGS_token_file); !path.empty()) {
    absl::StatusOr<std::string> read = rpc::ReadBearerToken(path);
    if (!read.ok()) {
      std::cerr << read.status().message() << "\n";
      return 2;
    }
    token = *read;
  }
  absl::StatusOr<std::shared_ptr<grpc::Channel>> channel =
      rpc::MakeChannel(absl::GetFlag(FLAGS_target), channel_options);
  if (!channel.ok()) {
    std::cerr << "negrasp-eval: --ca: " << channel.status().message() << "\n";
    return 2;
  }
  auto stub = v1::GraspGateway::NewStub(*channel);
  std::unique_ptr<v1::PhysicsValidator::Stub> physics_stub;
  if (const std::string target = absl::GetFlag(FLAGS_candidates_physics); !target.empty()) {
    absl::StatusOr<std::shared_ptr<grpc::Channel>> physics_channel =
        rpc::MakeChannel(target, channel_options);
    if (!physics_channel.ok()) {
      std::cerr << "negrasp-eval: --candidates_physics: " << physics_channel.status() << "\n";
      return 2;
    }
    physics_stub = v1::PhysicsValidator::NewStub(*physics_channel);
  }
  std::vector<v1::ObjectModel> objects(data.objects.size());
  std::vector<bool> have(data.objects.size(), false);
  for (const auto& c : cases) {
    if (have[c.object]) continue;
    auto o = eval::ObjectForCase(data, c);
    if (!o.ok()) {
      std::cerr << o.status() << "\n";
      return 1;
    }
    objects[c.object] = *o;
    have[c.object] = true;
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
  // Every method under the first seed, then under the next, and so on.
  std::vector<std::pair<int, std::string>> runs;
  for (int seed : *seeds) {
    for (const std::string& method : Methods()) runs.emplace_back(seed, method);
  }
  // Timings of earlier runs into the same folder stay (run-tables.sh runs in several calls).
  nlohmann::json timing = nlohmann::json::object();
  if (std::ifstream in(out / "run_timing.json"); in) {
    nlohmann::json earlier = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (earlier.is_object()) timing = earlier;
  }
  for (const auto& run : runs) {
    const int seed = run.first;
    const std::string& method = run.second;
    auto config = eval::MethodConfig(method);
    if (!config.ok()) {
      std::cerr << config.status() << "\n";
      return 2;
    }
    if (absl::GetFlag(FLAGS_resume)) {
      auto done = eval::ReadPredictions(eval::PredictionFile(out.string(), method, seed));
      std::set<int> answered;
      if (done.ok()) {
        for (const eval::Prediction& p : *done) {
          if (p.code == 0) answered.insert(p.case_id);
        }
      }
      const bool complete = std::all_of(cases.begin(), cases.end(), [&](const eval::EvalCase& c) {
        return answered.count(c.id) > 0;
      });
      if (complete) {
        std::cerr << "negrasp-eval: " << method << " seed " << seed << " already answered, "
                  << "skipped (--resume)\n";
        continue;
      }
    }
    std::vector<eval::Prediction> rows(cases.size());
    std::vector<std::string> candidate_rows(cases.size());
    std::atomic<size_t> next{0};
    std::atomic<int> done{0};
    const auto t0 = std::chrono::steady_clock::now();
    auto worker = [&] {
      for (size_t i = next++; i < cases.size(); i = next++) {
        const eval::EvalCase& c = cases[i];
        v1::GraspRequest request;
        request.set_request_id(absl::StrCat(eval::MethodFileName(method), "-", c.id));
        *request.mutable_object() = objects[c.object];
        request.set_instruction(c.instruction);
        *request.mutable_steering() = *config;
        request.mutable_steering()->set_seed(1 + c.id + (seed - 1) * kSeedStride);
        request.set_validate(absl::GetFlag(FLAGS_validate));
        request.set_physics_checked_selection(absl::GetFlag(FLAGS_physics_checked_selection));
        // Every particle, for the particle-level columns (scores::CaseScore).
        request.set_return_all_particles(true);
        grpc::ClientContext ctx;
        if (!token.empty()) ctx.AddMetadata("authorization", "Bearer " + token);
        ctx.set_deadline(std::chrono::system_clock::now() +
                         std::chrono::milliseconds(
                             static_cast<int64_t>(absl::GetFlag(FLAGS_timeout_s) * 1000)));
        v1::GraspResponse response;
        const auto s0 = std::chrono::steady_clock::now();
        grpc::Status s = stub->Grasp(&ctx, request, &response);
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
        rows[i] = eval::FromResponse(c.id, response, s.error_code(), s.error_message(), dt);
        if (physics_stub && s.ok()) {
          absl::StatusOr<nlohmann::json> row = eval::ValidateCandidates(
              *physics_stub, objects[c.object], response, absl::GetFlag(FLAGS_timeout_s));
          nlohmann::json line = row.ok() ? *row : nlohmann::json{{"error", row.status().ToString()}};
          line["case"] = c.id;
          candidate_rows[i] = line.dump();
        }
        const int n = ++done;
        if (n % 10 == 0 || n == static_cast<int>(cases.size())) {
          const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::cerr << absl::StrFormat("\r[%s seed %d] %d/%zu cases  %.1f s  ETA %.0f s   ",
                                       method, seed, n, cases.size(), el,
                                       el / n * (cases.size() - n));
        }
      }
    };
    std::vector<std::thread> threads;
    for (int w = 0; w < std::max(1, absl::GetFlag(FLAGS_concurrency)); ++w) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << "\n";
    timing[seed == 1 ? method : absl::StrCat(method, " seed ", seed)] = {{"wall_s", wall},
                                                                          {"cases", cases.size()}};
    if (physics_stub) {
      const fs::path file = fs::path(eval::PredictionFile(out.string(), method, seed));
      fs::create_directories(out / "candidates");
      std::ofstream candidates_out(out / "candidates" / file.filename());
      for (const std::string& line : candidate_rows) {
        if (!line.empty()) candidates_out << line << "\n";
      }
    }
    absl::Status w =
        eval::WritePredictions(eval::PredictionFile(out.string(), method, seed), rows);
    if (!w.ok()) {
      std::cerr << w << "\n";
      return 1;
    }
    for (const eval::Prediction& p : rows) {
      if (!p.model.empty()) models.insert(p.model);
    }
  }
  std::ofstream(out / "run_timing.json") << timing.dump(2) << "\n";
  manifest.models.assign(models.begin(), models.end());
  if (absl::Status w = eval::WriteShardManifest(out.string(), manifest); !w.ok()) {
    std::cerr << w << "\n";
    return 1;
  }
  return 0;
}

struct MethodScores {
  std::vector<scores::ScoredCase> cases;        // over the shared case set, in case order
  std::vector<scores::ScoredCase> macro_cases;  // the cell plan applied: what macro averages
  scores::Aggregate aggregate;  // micro over `cases`; macro and cells over `macro_cases`
  double diversity_translation_cm = 0, diversity_rotation_deg = 0, diversity_joints_deg = 0;
  double mean_sample_s = 0;
  // Physics (FCL against the mesh) of the returned grasps that were validated, metres.
  std::vector<float> physics_penetration_m;
  double mean_refine_s = 0, mean_physics_tries = 0;
};

using eval::Quantile;

// Predictions per method, then per seed, then per case id.
using PredictionTable = std::map<std::string, std::map<int, std::map<int, eval::Prediction>>>;

// Diversity (DexGYS): per object, std of translation (cm), rotation (deg), joints (deg),
// averaged over objects with at least two grasps.
void AddDiversity(
    const std::map<int, std::vector<std::array<double, hand::kPoseDim>>>& poses_by_object,
    MethodScores* ms) {
  int objects_counted = 0;
  for (const auto& [o, poses] : poses_by_object) {
    if (poses.size() < 2) continue;
    auto stdev = [&poses](int lo, int hi) {
      double total = 0;
      for (int k = lo; k < hi; ++k) {
        double mean = 0, sq = 0;
        for (const auto& q : poses) mean += q[k];
        mean /= poses.size();
        for (const auto& q : poses) sq += (q[k] - mean) * (q[k] - mean);
        total += std::sqrt(sq / poses.size());
      }
      return total / (hi - lo);
    };
    ms->diversity_translation_cm += 100 * stdev(hand::kTranslationOffset, hand::kRotationOffset);
    ms->diversity_rotation_deg += 180 / M_PI * stdev(hand::kRotationOffset, hand::kJointOffset);
    ms->diversity_joints_deg += 180 / M_PI * stdev(hand::kJointOffset, hand::kPoseDim);
    ++objects_counted;
  }
  if (objects_counted > 0) {
    ms->diversity_translation_cm /= objects_counted;
    ms->diversity_rotation_deg /= objects_counted;
    ms->diversity_joints_deg /= objects_counted;
  }
}

// One method's predictions on the shared cases S, scored by Eq. 7-9, with the cell plan applied
// to the macro averages (eval_stats.h) and micro averages over all of S.
MethodScores ScoreMethod(const dataset::Dataset& data,
                         const std::map<int, const eval::EvalCase*>& by_id,
                         const std::vector<int>& shared,
                         const std::map<int, eval::Prediction>& preds,
                         const eval::CellPlan& plan, std::map<int, geometry::PointKdTree>* trees) {
  const hand::ShadowHandModel& hand_model = hand::ShadowHandModel::Default();
  MethodScores ms;
  std::map<int, std::vector<std::array<double, hand::kPoseDim>>> poses_by_object;
  double sample_sum = 0;
  for (int id : shared) {
    const eval::EvalCase& c = *by_id.at(id);
    const eval::Prediction& p = preds.at(id);
    const dataset::ObjectRecord& object = data.objects[c.object];
    std::array<double, hand::kPoseDim> pose{};
    for (int k = 0; k < hand::kPoseDim; ++k) pose[k] = p.pose[k];
    poses_by_object[c.object].push_back(pose);
    const auto surface = hand_model.SurfacePointsEigen(pose.data());
    std::vector<Eigen::Vector3f> hand_points;
    hand_points.reserve(surface.size());
    for (const auto& q : surface) hand_points.push_back(q.cast<float>());
    std::vector<Eigen::Vector3f> object_points;
    for (const auto& q : object.points) object_points.emplace_back(q[0], q[1], q[2]);
    std::vector<int> labels(object.labels.begin(), object.labels.end());
    scores::CaseScore score = scores::ScoreCase(hand_points, object_points, labels,
                                                  c.forbidden_label, c.target_labels, p.stable);
    auto tree = trees->find(c.object);
    if (tree == trees->end()) {
      tree = trees->emplace(c.object, geometry::PointKdTree(object_points)).first;
    }
    score.penetration_m =
        static_cast<float>(hand::MaxObjectPointDepthInHand(tree->second, pose.data()));
    if (p.particle_viol >= 0) score.particle_viol = p.particle_viol;
    if (p.particle_spread_m >= 0) score.particle_spread_m = p.particle_spread_m;
    ms.cases.push_back({c.cell(), score});
    sample_sum += p.sample_s;
    if (p.physics_penetration_m >= 0) ms.physics_penetration_m.push_back(p.physics_penetration_m);
    ms.mean_refine_s += p.refine_s;
    ms.mean_physics_tries += p.physics_tries;
  }
  if (!shared.empty()) {
    ms.mean_refine_s /= shared.size();
    ms.mean_physics_tries /= shared.size();
    ms.mean_sample_s = sample_sum / shared.size();
  }
  ms.macro_cases = eval::ApplyCellPlan(plan, ms.cases);
  ms.aggregate = scores::AggregateScores(ms.cases);
  const scores::Aggregate macro = scores::AggregateScores(ms.macro_cases);
  ms.aggregate.macro = macro.macro;
  ms.aggregate.cells = macro.cells;
  AddDiversity(poses_by_object, &ms);
  return ms;
}

// Markdown: the difficulty of the evaluated cases beside the paper's (issue 16, item 2).
std::string DifficultySection(const eval::Difficulty& d,
                              const std::map<std::string, MethodScores>& scores) {
  const auto bon = scores.find("bon");
  const std::string bon_viol =
      bon == scores.end()
          ? std::string("– (bon not scored)")
          : absl::StrFormat("%.1f %%", 100 * bon->second.aggregate.macro[static_cast<int>(
                                                 scores::Metric::kViol)]);
  return absl::StrFormat(
      "## Difficulty of the evaluated cases\n\n"
      "| statistic | here | paper |\n|---|---|---|\n"
      "| median avoidance margin of the reference grasp (mm) | %.1f | 26.4 |\n"
      "| ground-truth grasps per object touching the forbidden part (median / mean over %d "
      "(object, part) pairs) | %.1f %% / %.1f %% | – |\n"
      "| BoN Viol. (macro) | %s | 19.6 %% |\n\n",
      d.median_avoid_margin_mm, d.object_part_pairs, 100 * d.median_touching_share,
      100 * d.mean_touching_share, bon_viol);
}

// Markdown: every cell's size and fate under the cell-size rule (eval_stats.h).
std::string CellSizeSection(const eval::CellPlan& plan) {
  std::string md = absl::StrFormat(
      "## Cell sizes (floor %d cases)\n\nCells under the floor are pooled per category into "
      "`<category>/(merged)`; a pool still under the floor is dropped from the macro averages "
      "(micro keeps every case). %d macro cells; %d cases outside the macro averages.\n\n"
      "| cell | n | fate | averaged in |\n|---|---|---|---|\n",
      plan.min_cases, plan.macro_cells, plan.dropped_cases);
  for (const eval::CellFate& f : plan.cells) {
    md += absl::StrFormat("| %s | %d | %s | %s |\n", f.cell, f.cases, eval::CellFateName(f.kind),
                          f.macro_cell.empty() ? "–" : f.macro_cell);
  }
  return md;
}

// Markdown and JSON: macro Viol and CSR over seeds, mean ± σ (issue 16, item 5), and which
// differences to the baseline are under the larger σ of the two.
std::string SeedSection(const std::map<std::string, std::vector<MethodScores>>& by_seed,
                        const std::vector<int>& seeds, const std::string& baseline,
                        nlohmann::json* results) {
  using scores::Metric;
  std::map<std::string, std::map<Metric, eval::MeanSigma>> spread;
  // The paper's σ rows are Viol. and CSR; TSR is added because physics makes it the noisiest here.
  constexpr Metric kSpread[] = {Metric::kViol, Metric::kCsr, Metric::kTsr};
  for (const auto& [m, runs] : by_seed) {
    for (Metric metric : kSpread) {
      std::vector<double> v;
      for (const MethodScores& r : runs) v.push_back(r.aggregate.macro[static_cast<int>(metric)]);
      spread[m][metric] = eval::MeanAndSigma(v);
      (*results)["seeds"][m][scores::MetricName(metric)] = {
          {"mean", spread[m][metric].mean}, {"sigma", spread[m][metric].sigma},
          {"runs", spread[m][metric].n}};
    }
  }
  std::string md = absl::StrFormat(
      "## Run-to-run variance (seeds %s)\n\nMacro over the same cells; mean ± σ (sample standard "
      "deviation over seeds). A difference to `%s` smaller than the larger σ of the two is "
      "marked ≈ (within the seed floor).\n\n"
      "| Method | runs | Viol. (%%) | CSR (%%) | TSR (%%) |\n|---|---|---|---|---|\n",
      absl::StrJoin(seeds, ","), baseline);
  for (const auto& [m, per_metric] : spread) {
    std::string cells[std::size(kSpread)];
    int k = 0;
    for (Metric metric : kSpread) {
      const eval::MeanSigma& s = per_metric.at(metric);
      cells[k] = absl::StrFormat("%.1f ± %.1f", 100 * s.mean, 100 * s.sigma);
      const auto base = spread.find(baseline);
      if (m != baseline && base != spread.end()) {
        const eval::MeanSigma& b = base->second.at(metric);
        const double diff = s.mean - b.mean;
        const bool within = std::fabs(diff) < std::max(s.sigma, b.sigma);
        absl::StrAppendFormat(&cells[k], " (%+.1f%s)", 100 * diff, within ? " ≈" : "");
        (*results)["seeds"][m][scores::MetricName(metric)]["within_seed_floor_vs_" + baseline] =
            within;
      }
      ++k;
    }
    md += absl::StrFormat("| %s | %d | %s | %s | %s |\n", m, per_metric.at(Metric::kViol).n,
                          cells[0], cells[1], cells[2]);
  }
  return md + "\n";
}

int Score(const dataset::Dataset& data, const std::vector<eval::EvalCase>& cases) {
  const fs::path out = absl::GetFlag(FLAGS_out);
  absl::StatusOr<std::vector<int>> seeds = Seeds();
  if (!seeds.ok()) {
    std::cerr << seeds.status() << "\n";
    return 2;
  }
  std::map<int, const eval::EvalCase*> by_id;
  for (const auto& c : cases) by_id[c.id] = &c;
  std::vector<std::string> methods;
  PredictionTable preds;
  for (const std::string& method : Methods()) {
    for (int seed : *seeds) {
      auto rows = eval::ReadPredictions(eval::PredictionFile(out.string(), method, seed));
      if (!rows.ok()) {
        std::cerr << "skipping " << method << " seed " << seed << ": " << rows.status() << "\n";
        continue;
      }
      for (auto& p : *rows) preds[method][seed][p.case_id] = p;
    }
    if (preds[method].count(seeds->front())) methods.push_back(method);
    else preds.erase(method);
  }
  if (methods.empty()) {
    std::cerr << "no predictions under " << out << "\n";
    return 1;
  }
  // The evaluated set S: grounded and answered in every method and seed (shared, as in the paper).
  std::vector<int> shared;
  int no_region = 0, failed = 0;
  for (const auto& c : cases) {
    bool ok = true, grounded = true;
    for (const auto& [m, per_seed] : preds) {
      for (const auto& [seed, rows] : per_seed) {
        auto it = rows.find(c.id);
        if (it == rows.end() || it->second.code != 0) ok = false;
        else if (it->second.no_region) grounded = false;
      }
    }
    if (!ok) ++failed;
    else if (!grounded) ++no_region;
    else shared.push_back(c.id);
  }
  std::vector<std::string> shared_cells;
  std::vector<eval::EvalCase> shared_cases;
  for (int id : shared) {
    shared_cells.push_back(by_id[id]->cell());
    shared_cases.push_back(*by_id[id]);
  }
  const eval::CellPlan plan = eval::PlanCells(shared_cells, absl::GetFlag(FLAGS_min_cell_cases));
  if (plan.macro_cells == 0) {
    std::cerr << "negrasp-eval: every cell is under the floor of " << plan.min_cases
              << " cases: no macro average (lower --min_cell_cases to see one)\n";
  }
  const eval::Difficulty difficulty = eval::ComputeDifficulty(data, shared_cases);
  std::map<int, geometry::PointKdTree> trees;
  std::map<std::string, MethodScores> scores;
  std::map<std::string, std::vector<MethodScores>> by_seed;  // methods with several seeds
  for (const auto& m : methods) {
    scores[m] = ScoreMethod(data, by_id, shared, preds[m][seeds->front()], plan, &trees);
    if (preds[m].size() < 2) continue;
    for (const auto& [seed, rows] : preds[m]) {
      by_seed[m].push_back(seed == seeds->front() ? scores[m]
                                                  : ScoreMethod(data, by_id, shared, rows, plan,
                                                                &trees));
    }
  }
  // JSON results.
  using scores::Metric;
  const std::vector<Metric> table = {Metric::kViol, Metric::kCont, Metric::kClear, Metric::kCsr,
                                     Metric::kTsr,  Metric::kHit,  Metric::kContact,
                                     Metric::kStable, Metric::kPenetration,
                                     Metric::kParticleViol, Metric::kParticleSpread};
  nlohmann::json results;
  results["cases_total"] = cases.size();
  results["cases_evaluated"] = shared.size();
  results["cases_no_region"] = no_region;
  results["cases_failed"] = failed;
  results["difficulty"] = {{"median_avoid_margin_mm", difficulty.median_avoid_margin_mm},
                           {"object_part_pairs", difficulty.object_part_pairs},
                           {"median_touching_share", difficulty.median_touching_share},
                           {"mean_touching_share", difficulty.mean_touching_share}};
  results["cell_plan"]["min_cases"] = plan.min_cases;
  results["cell_plan"]["macro_cells"] = plan.macro_cells;
  results["cell_plan"]["dropped_cases"] = plan.dropped_cases;
  for (const eval::CellFate& f : plan.cells) {
    results["cell_plan"]["cells"][f.cell] = {
        {"cases", f.cases}, {"fate", eval::CellFateName(f.kind)}, {"macro_cell", f.macro_cell}};
  }
  for (const auto& m : methods) {
    const MethodScores& ms = scores[m];
    nlohmann::json jm;
    for (Metric metric : table) {
      jm["macro"][scores::MetricName(metric)] = ms.aggregate.macro[static_cast<int>(metric)];
      jm["micro"][scores::MetricName(metric)] = ms.aggregate.micro[static_cast<int>(metric)];
    }
    jm["cells"] = ms.aggregate.cells;
    jm["diversity"] = {{"translation_cm", ms.diversity_translation_cm},
                       {"rotation_deg", ms.diversity_rotation_deg},
                       {"joints_deg", ms.diversity_joints_deg}};
    jm["mean_sample_s"] = ms.mean_sample_s;
    jm["mean_refine_s"] = ms.mean_refine_s;
    jm["mean_physics_tries"] = ms.mean_physics_tries;
    jm["physics_validated"] = ms.physics_penetration_m.size();
    if (!ms.physics_penetration_m.empty()) {
      jm["physics_penetration_mm"] = {
          {"median", 1000 * Quantile(ms.physics_penetration_m, 0.5)},
          {"p90", 1000 * Quantile(ms.physics_penetration_m, 0.9)}};
    }
    results["methods"][m] = jm;
  }
  const std::string baseline = absl::GetFlag(FLAGS_baseline);
  const int B = absl::GetFlag(FLAGS_bootstrap);
  std::map<std::string, std::map<Metric, scores::BootstrapInterval>> intervals;
  std::map<std::string, int> varying_cells;  // Viol cells that contribute variance, per method
  if (scores.count(baseline)) {
    const auto& base = scores[baseline].macro_cases;
    for (const auto& m : methods) {
      if (m == baseline) continue;
      for (Metric metric : {Metric::kViol, Metric::kCont, Metric::kClear, Metric::kCsr, Metric::kTsr}) {
        auto d = scores::PairedBootstrap(base, scores[m].macro_cases, metric, B, 17);
        const int varying =
            eval::CellsContributingVariance(base, scores[m].macro_cases, metric);
        if (metric == Metric::kViol) varying_cells[m] = varying;
        intervals[m][metric] = d;
        results["bootstrap_vs_" + baseline][m][scores::MetricName(metric)] = {
            {"difference", d.difference}, {"low", d.low}, {"high", d.high},
            {"excludes_zero", d.excludes_zero()}, {"cells_contributing_variance", varying}};
      }
    }
  }
  // The sweep tables' differences are to the final configuration, `full`.
  std::map<std::string, std::map<Metric, scores::BootstrapInterval>> vs_full;
  if (scores.count("full")) {
    for (const std::string& m : eval::SweepMethods()) {
      if (!scores.count(m) || m.rfind("full@", 0) != 0) continue;
      for (Metric metric : {Metric::kViol, Metric::kCsr, Metric::kTsr}) {
        vs_full[m][metric] =
            scores::PairedBootstrap(scores["full"].macro_cases, scores[m].macro_cases, metric, B, 19);
        const auto& d = vs_full[m][metric];
        results["bootstrap_vs_full"][m][scores::MetricName(metric)] = {
            {"difference", d.difference}, {"low", d.low}, {"high", d.high},
            {"excludes_zero", d.excludes_zero()}};
      }
    }
  }
  std::map<std::string, const std::vector<scores::ScoredCase>*> macro_cases;
  for (const auto& [m, ms] : scores) macro_cases[m] = &ms.macro_cases;
  const std::string churn_md = eval::ChurnCheckSection(macro_cases, B, &results);
  const std::string seed_md =
      by_seed.empty() ? std::string() : SeedSection(by_seed, *seeds, baseline, &results);
  std::ofstream(out / "results.json") << results.dump(2) << "\n";

  // Markdown report laid out like the paper's Tables 1-3.
  auto pct = [](double v) { return std::isfinite(v) ? absl::StrFormat("%.1f", 100 * v) : std::string("–"); };
  auto mm = [](double v) { return std::isfinite(v) ? absl::StrFormat("%.1f", 1000 * v) : std::string("–"); };
  auto ci = [&](const std::string& m, Metric metric, bool percent) -> std::string {
    auto it = intervals.find(m);
    if (it == intervals.end()) return "";
    const auto& d = it->second[metric];
    const double s = percent ? 100 : 1000;
    return absl::StrFormat(" (%+.1f [%+.1f, %+.1f]%s)", s * d.difference, s * d.low, s * d.high,
                           d.excludes_zero() ? "*" : "");
  };
  auto row = [&](const std::string& label, const std::string& m) {
    const auto& a = scores[m].aggregate.macro;
    return absl::StrCat("| ", label, " | ", pct(a[0]), ci(m, Metric::kViol, true), " | ", pct(a[1]),
                        " | ", mm(a[2]), " | ", pct(a[3]), ci(m, Metric::kCsr, true), " | ",
                        pct(a[4]), ci(m, Metric::kTsr, true), " |\n");
  };
  std::string md = absl::StrCat("# NegGrasp evaluation (synthetic ", absl::GetFlag(FLAGS_split),
                                " split)\n\n");
  absl::StrAppendFormat(&md,
                        "%zu test cases; %zu evaluated (grounded and answered by every method), "
                        "%d with no grounded region, %d failed calls. Macro averages over %d "
                        "(category, forbidden part) cells of at least %d cases (see Cell sizes); "
                        "τ_v = 4 mm. In parentheses: the difference to `%s` with its 95%% "
                        "stratified paired bootstrap interval (B = %d, cases resampled within "
                        "cells); * marks an interval excluding zero.",
                        cases.size(), shared.size(), no_region, failed,
                        scores.begin()->second.aggregate.cells, plan.min_cases, baseline, B);
  if (!varying_cells.empty()) {
    md += " Cells contributing variance to the Viol. interval:";
    for (const auto& [m, k] : varying_cells) {
      absl::StrAppendFormat(&md, " %s %d of %d;", m, k, plan.macro_cells);
    }
    md.back() = '.';
  }
  md += "\n\n" + DifficultySection(difficulty, scores);
  const std::string header =
      "| Method | Viol. ↓ (%) | Cont. ↓ (%) | Clear. ↑ (mm) | CSR ↑ (%) | TSR ↑ (%) |\n"
      "|---|---|---|---|---|---|\n";
  md += "## Table 1: main comparison (same generator)\n\n" + header;
  const std::vector<std::pair<std::string, std::string>> main_rows = {
      {"single (mixed instruction)", "single"}, {"best-of-N (decomposed)", "bon"},
      {"ours: BoN + steering (full)", "full"}};
  for (const auto& [label, m] : main_rows) {
    if (scores.count(m)) md += row(label, m);
  }
  md += "\n## Table 2: ablation\n\n" + header;
  for (const auto& [label, m] : std::vector<std::pair<std::string, std::string>>{
           {"BoN", "bon"}, {"+ CFG", "cfg"}, {"+ CFG + SMC (η = 0)", "smc"},
           {"+ CFG + SMC + churn (full)", "full"}}) {
    if (scores.count(m)) md += row(label, m);
  }
  auto sweep_row = [&](const eval::SweepRow& r) {
    const auto& a = scores[r.method].aggregate.macro;
    auto d = [&](Metric metric) -> std::string {
      auto it = vs_full.find(r.method);
      if (it == vs_full.end()) return "";
      const auto& iv = it->second[metric];
      return absl::StrFormat(" (%+.1f [%+.1f, %+.1f]%s)", 100 * iv.difference, 100 * iv.low,
                             100 * iv.high, iv.excludes_zero() ? "*" : "");
    };
    return absl::StrCat("| ", r.label, " | ", pct(a[0]), d(Metric::kViol), " | ", pct(a[1]),
                        " | ", mm(a[2]), " | ", pct(a[3]), d(Metric::kCsr), " | ", pct(a[4]),
                        d(Metric::kTsr), " |\n");
  };
  md += eval::SweepTablesSection(sweep_row, [&](const std::string& m) { return scores.count(m) > 0; },
                                 &results);
  md += churn_md;
  // Settings outside the paper's tables (e.g. full@refine=off, full@margin=20).
  std::string other_rows;
  const std::vector<std::string> swept = eval::SweepMethods();
  for (const auto& m : methods) {
    if (m.find('@') != std::string::npos &&
        std::find(swept.begin(), swept.end(), m) == swept.end()) {
      other_rows += row(m, m);
    }
  }
  if (!other_rows.empty()) md += "\n## Other settings (differences to `" + baseline + "`)\n\n" + header + other_rows;
  md += "\n## Extras (DexGYS columns, micro over the evaluated cases)\n\n"
        "| Method | penetration (mm, mean) | Hit (%) | Contact (%) | Stable (%) | diversity t (cm) / R (°) / q (°) | particles within τ_v of F (%, macro) | particle spread (mm, macro) | sampler time (s, mean) |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : methods) {
    const auto& ms = scores[m];
    const auto& a = ms.aggregate.micro;
    const auto& macro = ms.aggregate.macro;
    md += absl::StrFormat("| %s | %.1f | %s | %s | %s | %.2f / %.1f / %.1f | %s | %s | %.2f |\n", m,
                          1000 * a[static_cast<int>(Metric::kPenetration)],
                          pct(a[static_cast<int>(Metric::kHit)]),
                          pct(a[static_cast<int>(Metric::kContact)]),
                          pct(a[static_cast<int>(Metric::kStable)]), ms.diversity_translation_cm,
                          ms.diversity_rotation_deg, ms.diversity_joints_deg,
                          pct(macro[static_cast<int>(Metric::kParticleViol)]),
                          mm(macro[static_cast<int>(Metric::kParticleSpread)]), ms.mean_sample_s);
  }
  md += absl::StrFormat(
      "\n## Executability (physics: FCL against the mesh, limit %.0f mm; micro)\n\n"
      "| Method | validated | penetration median / p90 (mm) | under the limit (%%) | Stable (%%) | "
      "validations per request | refinement time (s, mean) |\n|---|---|---|---|---|---|---|\n",
      1000 * physics::kPenetrationThreshold_m);
  for (const auto& m : methods) {
    const auto& ms = scores[m];
    const auto& pen = ms.physics_penetration_m;
    const double under =
        pen.empty() ? std::nan("")
                    : static_cast<double>(std::count_if(pen.begin(), pen.end(), [](float v) {
                        return v < physics::kPenetrationThreshold_m;
                      })) / pen.size();
    md += absl::StrFormat("| %s | %d | %.1f / %.1f | %s | %s | %.2f | %.3f |\n", m, pen.size(),
                          1000 * Quantile(pen, 0.5), 1000 * Quantile(pen, 0.9), pct(under),
                          pct(ms.aggregate.micro[static_cast<int>(Metric::kStable)]),
                          ms.mean_physics_tries, ms.mean_refine_s);
  }
  md += "\n## Micro averages\n\n" + header;
  for (const auto& m : methods) {
    const auto& a = scores[m].aggregate.micro;
    md += absl::StrCat("| ", m, " | ", pct(a[0]), " | ", pct(a[1]), " | ", mm(a[2]), " | ",
                       pct(a[3]), " | ", pct(a[4]), " |\n");
  }
  md += "\n" + seed_md + CellSizeSection(plan);
  // Per-cell table for the main methods.
  md += "\n## Per cell (Viol. / CSR, %)\n\n| cell | n |";
  for (const auto& m : methods) md += " " + m + " |";
  md += "\n|---|---|";
  for (size_t i = 0; i < methods.size(); ++i) md += "---|";
  md += "\n";
  std::map<std::string, std::vector<int>> cell_rows;
  const auto& first = scores[methods[0]].cases;
  for (int i = 0; i < static_cast<int>(first.size()); ++i) cell_rows[first[i].cell].push_back(i);
  // Full steering per cell for the per-cell plot (the last method when full was not run).
  const bool has_full = std::find(methods.begin(), methods.end(), "full") != methods.end();
  const std::string cell_method = has_full ? "full" : methods.back();
  for (const auto& [cell, idx] : cell_rows) {
    md += absl::StrCat("| ", cell, " | ", idx.size(), " |");
    for (const auto& m : methods) {
      double v = 0, s = 0;
      for (int i : idx) {
        v += scores[m].cases[i].score.viol;
        s += scores[m].cases[i].score.csr;
      }
      md += absl::StrFormat(" %.0f / %.0f |", 100 * v / idx.size(), 100 * s / idx.size());
    }
    md += "\n";
  }
  // The figures are drawn from results.json (again: the sweep tables' layout joined it above)
  // and this report's per-cell table.
  std::ofstream(out / "results.json") << results.dump(2) << "\n";
  std::ofstream(out / "report.md") << md;
  if (auto figures = eval::WritePlots(out.string(), cell_method); figures.ok()) {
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
  absl::StatusOr<eval::MergedRun> merged = eval::MergeShards(
      data, absl::GetFlag(FLAGS_dataset),
      absl::StrSplit(absl::GetFlag(FLAGS_inputs), ',', absl::SkipEmpty()), absl::GetFlag(FLAGS_out));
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
