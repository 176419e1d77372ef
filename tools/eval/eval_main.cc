// negrasp-eval: the NegGrasp evaluation through the gateway, and the paper-style report.
//
//   negrasp-eval run   --dataset=data/small --target=127.0.0.1:7000 --out=out/eval
//                      [--methods=single,bon,cfg,smc,full] [--sweeps] [--limit=0] [--validate]
//   negrasp-eval score --dataset=data/small --out=out/eval
//
// run writes out/predictions/<method>.jsonl (one JSON line per case); score recomputes every
// table from those files: out/results.json, out/report.md and out/*.png. A method is a mode with
// optional knobs: "full", "full@N=32", "full@w=8", "full@eta=0.3", "full@R=5+15".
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
#include "common/hand/shadow_hand.h"
#include "common/metrics/metrics.h"
#include "common/physics/protocol.h"
#include "common/rpc/client.h"
#include "gateway.grpc.pb.h"
#include "nlohmann/json.hpp"
#include "tools/eval/eval_cases.h"
#include "tools/eval/eval_plots.h"

ABSL_FLAG(std::string, dataset, "data/small", "Dataset directory (negrasp-gen-dataset output)");
ABSL_FLAG(std::string, target, "127.0.0.1:7000", "Gateway address");
ABSL_FLAG(std::string, out, "out/eval", "Output directory");
ABSL_FLAG(std::string, methods, "single,bon,cfg,smc,full,full@refine=off",
          "Methods to run or score: a mode, optionally @knob=value;... with knobs N, S, w, eta, "
          "lambda, R (steps joined by +), refine (on|off), refine_steps, refine_k");
ABSL_FLAG(bool, physics_checked_selection, false,
          "Ask the gateway to validate the refined candidates in order and return the first "
          "stable one (needs --validate)");
ABSL_FLAG(bool, sweeps, false, "Add the sweeps of N, w, eta and R to --methods");
ABSL_FLAG(int, limit, 0, "Evaluate at most this many cases, evenly spread (0 = all)");
ABSL_FLAG(std::string, split, "test",
          "Split to evaluate: test (every reported figure) or train (choosing settings)");
ABSL_FLAG(int, concurrency, 4, "Requests in flight");
ABSL_FLAG(bool, validate, true, "Physics validation of every grasp (Stable, TSR)");
ABSL_FLAG(double, timeout_s, 600, "Deadline per request");
ABSL_FLAG(int, bootstrap, 10000, "Bootstrap resamples B");
ABSL_FLAG(std::string, baseline, "bon", "Method the bootstrap differences are taken against");

namespace {

using namespace negrasp;
namespace fs = std::filesystem;

const std::vector<std::string> kSweeps = {"full@N=4", "full@N=8",  "full@N=32", "full@w=1",
                                          "full@w=8", "full@eta=0", "full@eta=0.3",
                                          "full@R=5+15", "full@R=15"};

std::vector<std::string> Methods() {
  std::vector<std::string> m = absl::StrSplit(absl::GetFlag(FLAGS_methods), ',', absl::SkipEmpty());
  if (absl::GetFlag(FLAGS_sweeps)) m.insert(m.end(), kSweeps.begin(), kSweeps.end());
  return m;
}

absl::StatusOr<v1::SteeringConfig> MethodConfig(const std::string& method) {
  v1::SteeringConfig c;
  std::vector<std::string> parts = absl::StrSplit(method, '@');
  const std::string& mode = parts[0];
  if (mode == "single") c.set_mode(v1::STEERING_MODE_SINGLE);
  else if (mode == "bon") c.set_mode(v1::STEERING_MODE_BON);
  else if (mode == "cfg") c.set_mode(v1::STEERING_MODE_CFG);
  else if (mode == "smc") c.set_mode(v1::STEERING_MODE_SMC);
  else if (mode == "full") c.set_mode(v1::STEERING_MODE_FULL);
  else return absl::InvalidArgumentError(absl::StrCat("unknown mode in method '", method, "'"));
  if (parts.size() > 1) {
    for (absl::string_view kv : absl::StrSplit(parts[1], ';')) {
      std::vector<std::string> p = absl::StrSplit(kv, '=');
      if (p.size() != 2) return absl::InvalidArgumentError(absl::StrCat("bad knob in ", method));
      double v = 0;
      if (p[0] == "R") {
        c.set_resample_set(true);
        for (absl::string_view s : absl::StrSplit(p[1], '+')) {
          int step = 0;
          if (!absl::SimpleAtoi(s, &step)) return absl::InvalidArgumentError(method);
          c.add_resample_steps(step);
        }
        continue;
      }
      if (p[0] == "refine") {
        if (p[1] != "on" && p[1] != "off") {
          return absl::InvalidArgumentError(absl::StrCat("refine must be on or off in ", method));
        }
        c.mutable_refine()->set_mode(p[1] == "on" ? v1::REFINE_MODE_ON : v1::REFINE_MODE_OFF);
        continue;
      }
      if (!absl::SimpleAtod(p[1], &v)) return absl::InvalidArgumentError(method);
      if (p[0] == "N") c.set_num_particles(static_cast<int>(v));
      else if (p[0] == "S") c.set_num_steps(static_cast<int>(v));
      else if (p[0] == "w") { c.set_guidance_weight(v); c.set_guidance_weight_set(true); }
      else if (p[0] == "eta") { c.set_churn_eta(v); c.set_churn_eta_set(true); }
      else if (p[0] == "lambda") c.set_lambda(v);
      else if (p[0] == "refine_steps") c.mutable_refine()->set_steps(static_cast<int>(v));
      else if (p[0] == "refine_k") c.mutable_refine()->set_top_k(static_cast<int>(v));
      else return absl::InvalidArgumentError(absl::StrCat("unknown knob '", p[0], "'"));
    }
  }
  return c;
}

std::string FileName(const std::string& method) {
  std::string f = method;
  for (char& ch : f) {
    if (ch == '@' || ch == '=' || ch == ';' || ch == '+') ch = '_';
  }
  return f;
}

int Run(const dataset::Dataset& data, const std::vector<eval::EvalCase>& cases) {
  const fs::path out = absl::GetFlag(FLAGS_out);
  fs::create_directories(out / "predictions");
  rpc::ChannelOptions channel_options;
  auto stub = v1::GraspGateway::NewStub(rpc::MakeChannel(absl::GetFlag(FLAGS_target), channel_options));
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
  nlohmann::json timing;
  for (const std::string& method : Methods()) {
    auto config = MethodConfig(method);
    if (!config.ok()) {
      std::cerr << config.status() << "\n";
      return 2;
    }
    std::vector<eval::Prediction> rows(cases.size());
    std::atomic<size_t> next{0};
    std::atomic<int> done{0};
    const auto t0 = std::chrono::steady_clock::now();
    auto worker = [&] {
      for (size_t i = next++; i < cases.size(); i = next++) {
        const eval::EvalCase& c = cases[i];
        v1::GraspRequest request;
        request.set_request_id(absl::StrCat(FileName(method), "-", c.id));
        *request.mutable_object() = objects[c.object];
        request.set_instruction(c.instruction);
        *request.mutable_steering() = *config;
        request.mutable_steering()->set_seed(1 + c.id);
        request.set_validate(absl::GetFlag(FLAGS_validate));
        request.set_physics_checked_selection(absl::GetFlag(FLAGS_physics_checked_selection));
        grpc::ClientContext ctx;
        ctx.set_deadline(std::chrono::system_clock::now() +
                         std::chrono::milliseconds(
                             static_cast<int64_t>(absl::GetFlag(FLAGS_timeout_s) * 1000)));
        v1::GraspResponse response;
        const auto s0 = std::chrono::steady_clock::now();
        grpc::Status s = stub->Grasp(&ctx, request, &response);
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
        rows[i] = eval::FromResponse(c.id, response, s.error_code(), s.error_message(), dt);
        const int n = ++done;
        if (n % 10 == 0 || n == static_cast<int>(cases.size())) {
          const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::cerr << absl::StrFormat("\r[%s] %d/%zu cases  %.1f s  ETA %.0f s   ", method, n,
                                       cases.size(), el, el / n * (cases.size() - n));
        }
      }
    };
    std::vector<std::thread> threads;
    for (int w = 0; w < std::max(1, absl::GetFlag(FLAGS_concurrency)); ++w) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << "\n";
    timing[method] = {{"wall_s", wall}, {"cases", cases.size()}};
    absl::Status w = eval::WritePredictions((out / "predictions" / (FileName(method) + ".jsonl")).string(), rows);
    if (!w.ok()) {
      std::cerr << w << "\n";
      return 1;
    }
  }
  std::ofstream(out / "run_timing.json") << timing.dump(2) << "\n";
  return 0;
}

struct MethodScores {
  std::vector<metrics::ScoredCase> cases;  // over the shared case set, in case order
  metrics::Aggregate aggregate;
  double diversity_translation_cm = 0, diversity_rotation_deg = 0, diversity_joints_deg = 0;
  double mean_sample_s = 0;
  // Physics (FCL against the mesh) of the returned grasps that were validated, metres.
  std::vector<float> physics_penetration_m;
  double mean_refine_s = 0, mean_physics_tries = 0;
};

// The q-quantile (0..1) of values by the nearest rank; NaN when empty.
double Quantile(std::vector<float> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * values.size()));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

int Score(const dataset::Dataset& data, const std::vector<eval::EvalCase>& cases) {
  const fs::path out = absl::GetFlag(FLAGS_out);
  std::map<int, const eval::EvalCase*> by_id;
  for (const auto& c : cases) by_id[c.id] = &c;
  std::vector<std::string> methods;
  std::map<std::string, std::map<int, eval::Prediction>> preds;
  for (const std::string& method : Methods()) {
    auto rows = eval::ReadPredictions((out / "predictions" / (FileName(method) + ".jsonl")).string());
    if (!rows.ok()) {
      std::cerr << "skipping " << method << ": " << rows.status() << "\n";
      continue;
    }
    methods.push_back(method);
    for (auto& p : *rows) preds[method][p.case_id] = p;
  }
  if (methods.empty()) {
    std::cerr << "no predictions under " << out << "\n";
    return 1;
  }
  // The evaluated set S: grounded and answered in every method (shared, as in the paper).
  std::vector<int> shared;
  int no_region = 0, failed = 0;
  for (const auto& c : cases) {
    bool ok = true, grounded = true;
    for (const auto& m : methods) {
      auto it = preds[m].find(c.id);
      if (it == preds[m].end() || it->second.code != 0) ok = false;
      else if (it->second.no_region) grounded = false;
    }
    if (!ok) ++failed;
    else if (!grounded) ++no_region;
    else shared.push_back(c.id);
  }
  const hand::ShadowHandModel& hand_model = hand::ShadowHandModel::Default();
  std::map<int, geometry::PointKdTree> trees;
  std::map<std::string, MethodScores> scores;
  for (const auto& m : methods) {
    MethodScores& ms = scores[m];
    std::map<int, std::vector<std::array<double, 28>>> poses_by_object;
    double sample_sum = 0;
    for (int id : shared) {
      const eval::EvalCase& c = *by_id[id];
      const eval::Prediction& p = preds[m][id];
      const dataset::ObjectRecord& object = data.objects[c.object];
      std::array<double, 28> pose{};
      for (int k = 0; k < 28; ++k) pose[k] = p.pose[k];
      poses_by_object[c.object].push_back(pose);
      const auto surface = hand_model.SurfacePointsEigen(pose.data());
      std::vector<Eigen::Vector3f> hand_points;
      hand_points.reserve(surface.size());
      for (const auto& s : surface) hand_points.push_back(s.cast<float>());
      std::vector<Eigen::Vector3f> object_points;
      for (const auto& q : object.points) object_points.emplace_back(q[0], q[1], q[2]);
      std::vector<int> labels(object.labels.begin(), object.labels.end());
      metrics::CaseScore score = metrics::ScoreCase(hand_points, object_points, labels,
                                                    c.forbidden_label, c.target_labels, p.stable);
      auto tree = trees.find(c.object);
      if (tree == trees.end()) tree = trees.emplace(c.object, geometry::PointKdTree(object_points)).first;
      score.penetration_m = static_cast<float>(hand::MaxObjectPointDepthInHand(tree->second, pose.data()));
      ms.cases.push_back({c.cell(), score});
      sample_sum += p.sample_s;
      if (p.physics_penetration_m >= 0) ms.physics_penetration_m.push_back(p.physics_penetration_m);
      ms.mean_refine_s += p.refine_s;
      ms.mean_physics_tries += p.physics_tries;
    }
    if (!shared.empty()) {
      ms.mean_refine_s /= shared.size();
      ms.mean_physics_tries /= shared.size();
    }
    ms.aggregate = metrics::AggregateScores(ms.cases);
    ms.mean_sample_s = shared.empty() ? 0 : sample_sum / shared.size();
    // Diversity (DexGYS): per object, std of translation (cm), rotation (deg), joints (deg).
    int objects_counted = 0;
    for (const auto& [o, poses] : poses_by_object) {
      if (poses.size() < 2) continue;
      auto stdev = [&](int lo, int hi) {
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
      ms.diversity_translation_cm += 100 * stdev(0, 3);
      ms.diversity_rotation_deg += 180 / M_PI * stdev(3, 6);
      ms.diversity_joints_deg += 180 / M_PI * stdev(6, 28);
      ++objects_counted;
    }
    if (objects_counted > 0) {
      ms.diversity_translation_cm /= objects_counted;
      ms.diversity_rotation_deg /= objects_counted;
      ms.diversity_joints_deg /= objects_counted;
    }
  }
  // JSON results.
  using metrics::Metric;
  const std::vector<Metric> table = {Metric::kViol, Metric::kCont, Metric::kClear, Metric::kCsr,
                                     Metric::kTsr,  Metric::kHit,  Metric::kContact,
                                     Metric::kStable, Metric::kPenetration};
  nlohmann::json results;
  results["cases_total"] = cases.size();
  results["cases_evaluated"] = shared.size();
  results["cases_no_region"] = no_region;
  results["cases_failed"] = failed;
  for (const auto& m : methods) {
    const MethodScores& ms = scores[m];
    nlohmann::json jm;
    for (Metric metric : table) {
      jm["macro"][metrics::MetricName(metric)] = ms.aggregate.macro[static_cast<int>(metric)];
      jm["micro"][metrics::MetricName(metric)] = ms.aggregate.micro[static_cast<int>(metric)];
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
  std::map<std::string, std::map<Metric, metrics::BootstrapInterval>> intervals;
  if (scores.count(baseline)) {
    for (const auto& m : methods) {
      if (m == baseline) continue;
      for (Metric metric : {Metric::kViol, Metric::kCont, Metric::kClear, Metric::kCsr, Metric::kTsr}) {
        auto d = metrics::PairedBootstrap(scores[baseline].cases, scores[m].cases, metric, B, 17);
        intervals[m][metric] = d;
        results["bootstrap_vs_" + baseline][m][metrics::MetricName(metric)] = {
            {"difference", d.difference}, {"low", d.low}, {"high", d.high},
            {"excludes_zero", d.excludes_zero()}};
      }
    }
  }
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
                        "(category, forbidden part) cells; τ_v = 4 mm. In parentheses: the "
                        "difference to `%s` with its 95%% stratified paired bootstrap interval "
                        "(B = %d); * marks an interval excluding zero.\n\n",
                        cases.size(), shared.size(), no_region, failed,
                        scores.begin()->second.aggregate.cells, baseline, B);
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
  bool any_sweep = false;
  for (const auto& m : methods) any_sweep = any_sweep || m.find('@') != std::string::npos;
  if (any_sweep) {
    md += "\n## Table 3: sweeps (full steering)\n\n" + header;
    for (const auto& m : methods) {
      if (m.find('@') != std::string::npos) md += row(m, m);
    }
  }
  md += "\n## Extras (DexGYS columns, micro over the evaluated cases)\n\n"
        "| Method | penetration (mm, mean) | Hit (%) | Contact (%) | Stable (%) | diversity t (cm) / R (°) / q (°) | sampler time (s, mean) |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const auto& m : methods) {
    const auto& ms = scores[m];
    const auto& a = ms.aggregate.micro;
    md += absl::StrFormat("| %s | %.1f | %s | %s | %s | %.2f / %.1f / %.1f | %.2f |\n", m,
                          1000 * a[static_cast<int>(Metric::kPenetration)],
                          pct(a[static_cast<int>(Metric::kHit)]),
                          pct(a[static_cast<int>(Metric::kContact)]),
                          pct(a[static_cast<int>(Metric::kStable)]), ms.diversity_translation_cm,
                          ms.diversity_rotation_deg, ms.diversity_joints_deg, ms.mean_sample_s);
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
  // The figures are drawn from results.json and this report's per-cell table.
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

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args = absl::ParseCommandLine(argc, argv);
  if (args.size() < 2) {
    std::cerr << "usage: negrasp-eval run|score|all [--flags]\n";
    return 2;
  }
  auto data = dataset::Dataset::Load(absl::GetFlag(FLAGS_dataset));
  if (!data.ok()) {
    std::cerr << "negrasp-eval: " << data.status() << "\n";
    return 1;
  }
  absl::StatusOr<dataset::Split> split = dataset::ParseSplit(absl::GetFlag(FLAGS_split));
  if (!split.ok()) {
    std::cerr << split.status() << "\n";
    return 2;
  }
  const auto cases = eval::TestCases(*data, absl::GetFlag(FLAGS_limit), *split);
  std::cerr << "negrasp-eval: " << cases.size() << " " << absl::GetFlag(FLAGS_split)
            << " cases\n";
  const std::string command = args[1];
  if (command == "run") return Run(*data, cases);
  if (command == "score") return Score(*data, cases);
  if (command == "all") {
    const int rc = Run(*data, cases);
    return rc != 0 ? rc : Score(*data, cases);
  }
  std::cerr << "unknown command " << command << "\n";
  return 2;
}
