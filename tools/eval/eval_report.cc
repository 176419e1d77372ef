#include "tools/eval/eval_report.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/physics/protocol.h"
#include "tools/eval/eval_tables.h"

namespace negrasp::eval {
namespace {

using scores::Metric;
using Intervals = std::map<Metric, scores::BootstrapInterval>;

// The paired bootstrap intervals the tables print beside their figures.
struct Differences {
  std::map<std::string, Intervals> vs_baseline;
  std::map<std::string, int> varying_cells;  // Viol cells that contribute variance, per method
  std::map<std::string, Intervals> vs_full;  // the sweep tables' differences
};

constexpr char kTableHeader[] =
    "| Method | Viol. ↓ (%) | Cont. ↓ (%) | Clear. ↑ (mm) | CSR ↑ (%) | TSR ↑ (%) |\n"
    "|---|---|---|---|---|---|\n";

std::string Pct(double v) {
  return std::isfinite(v) ? absl::StrFormat("%.1f", 100 * v) : std::string("–");
}
std::string Mm(double v) {
  return std::isfinite(v) ? absl::StrFormat("%.1f", 1000 * v) : std::string("–");
}

double At(const std::vector<double>& values, Metric metric) {
  return values[static_cast<int>(metric)];
}

// " (difference [low, high])" in points, * when the interval excludes zero; "" without one.
std::string Difference(const Intervals* d, Metric metric) {
  if (d == nullptr) return "";
  const scores::BootstrapInterval& iv = d->at(metric);
  return absl::StrFormat(" (%+.1f [%+.1f, %+.1f]%s)", 100 * iv.difference, 100 * iv.low,
                         100 * iv.high, iv.excludes_zero() ? "*" : "");
}

const Intervals* Find(const std::map<std::string, Intervals>& intervals, const std::string& m) {
  auto it = intervals.find(m);
  return it == intervals.end() ? nullptr : &it->second;
}

// One row of kTableHeader's columns from Viol., Cont., Clear., CSR and TSR (indexed by Metric).
std::string TableRow(const std::string& label, const std::vector<double>& a, const Intervals* d) {
  return absl::StrCat("| ", label, " | ", Pct(a[0]), Difference(d, Metric::kViol), " | ", Pct(a[1]),
                      " | ", Mm(a[2]), " | ", Pct(a[3]), Difference(d, Metric::kCsr), " | ",
                      Pct(a[4]), Difference(d, Metric::kTsr), " |\n");
}

nlohmann::json IntervalJson(const scores::BootstrapInterval& d) {
  return {{"difference", d.difference},
          {"low", d.low},
          {"high", d.high},
          {"excludes_zero", d.excludes_zero()}};
}

// results.json's counts, difficulty and cell plan.
nlohmann::json RunJson(const ScoredRun& run) {
  nlohmann::json results;
  results["cases_total"] = run.cases_total;
  results["cases_evaluated"] = run.shared.size();
  results["cases_no_region"] = run.no_region;
  results["cases_failed"] = run.failed;
  const Difficulty& d = run.difficulty;
  results["difficulty"] = {{"median_avoid_margin_mm", d.median_avoid_margin_mm},
                           {"object_part_pairs", d.object_part_pairs},
                           {"median_touching_share", d.median_touching_share},
                           {"mean_touching_share", d.mean_touching_share}};
  results["cell_plan"]["min_cases"] = run.plan.min_cases;
  results["cell_plan"]["macro_cells"] = run.plan.macro_cells;
  results["cell_plan"]["dropped_cases"] = run.plan.dropped_cases;
  for (const CellFate& f : run.plan.cells) {
    results["cell_plan"]["cells"][f.cell] = {
        {"cases", f.cases}, {"fate", CellFateName(f.kind)}, {"macro_cell", f.macro_cell}};
  }
  return results;
}

// results.json's entry of one method.
nlohmann::json MethodJson(const MethodScores& ms) {
  constexpr Metric kMetrics[] = {
      Metric::kViol,        Metric::kCont,         Metric::kClear,         Metric::kCsr,
      Metric::kTsr,         Metric::kHit,          Metric::kContact,       Metric::kStable,
      Metric::kPenetration, Metric::kParticleViol, Metric::kParticleSpread};
  nlohmann::json jm;
  for (Metric metric : kMetrics) {
    jm["macro"][scores::MetricName(metric)] = At(ms.aggregate.macro, metric);
    jm["micro"][scores::MetricName(metric)] = At(ms.aggregate.micro, metric);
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
    jm["physics_penetration_mm"] = {{"median", 1000 * Quantile(ms.physics_penetration_m, 0.5)},
                                    {"p90", 1000 * Quantile(ms.physics_penetration_m, 0.9)}};
  }
  return jm;
}

// Every method against the baseline (Tables 1-2), the sweep settings against `full` (their
// tables hold every other knob at the final configuration); both into *results.
Differences Bootstrap(const ScoredRun& run, const ReportOptions& options, nlohmann::json* results) {
  const std::string& baseline = options.baseline;
  const int B = options.bootstrap_resamples;
  Differences out;
  if (run.scores.count(baseline)) {
    const auto& base = run.scores.at(baseline).macro_cases;
    for (const auto& m : run.methods) {
      if (m == baseline) continue;
      const auto& other = run.scores.at(m).macro_cases;
      for (Metric metric :
           {Metric::kViol, Metric::kCont, Metric::kClear, Metric::kCsr, Metric::kTsr}) {
        const scores::BootstrapInterval d = scores::PairedBootstrap(base, other, metric, B, 17);
        const int varying = CellsContributingVariance(base, other, metric);
        if (metric == Metric::kViol) out.varying_cells[m] = varying;
        out.vs_baseline[m][metric] = d;
        nlohmann::json j = IntervalJson(d);
        j["cells_contributing_variance"] = varying;
        (*results)["bootstrap_vs_" + baseline][m][scores::MetricName(metric)] = j;
      }
      // The particle-level violation share, when both runs carried their particles.
      if (std::isfinite(scores::Macro(base, Metric::kParticleViol)) &&
          std::isfinite(scores::Macro(other, Metric::kParticleViol))) {
        const scores::BootstrapInterval d =
            scores::PairedBootstrap(base, other, Metric::kParticleViol, B, 17);
        out.vs_baseline[m][Metric::kParticleViol] = d;
        (*results)["bootstrap_vs_" + baseline][m][scores::MetricName(Metric::kParticleViol)] =
            IntervalJson(d);
      }
    }
  }
  if (!run.scores.count("full")) return out;
  const auto& full = run.scores.at("full").macro_cases;
  for (const std::string& m : SweepMethods()) {
    if (!run.scores.count(m) || m.rfind("full@", 0) != 0) continue;
    for (Metric metric : {Metric::kViol, Metric::kCsr, Metric::kTsr}) {
      const scores::BootstrapInterval d =
          scores::PairedBootstrap(full, run.scores.at(m).macro_cases, metric, B, 19);
      out.vs_full[m][metric] = d;
      (*results)["bootstrap_vs_full"][m][scores::MetricName(metric)] = IntervalJson(d);
    }
  }
  return out;
}

// The title and the paragraph on what the tables average and how they are compared.
std::string Intro(const ScoredRun& run, const ReportOptions& options, const Differences& d) {
  std::string md = absl::StrCat("# NegGrasp evaluation (synthetic ", options.split, " split)\n\n");
  absl::StrAppendFormat(&md,
                        "%d test cases; %zu evaluated (grounded and answered by every method), "
                        "%d with no grounded region, %d failed calls. Macro averages over %d "
                        "(category, forbidden part) cells of at least %d cases (see Cell sizes); "
                        "τ_v = 4 mm. In parentheses: the difference to `%s` with its 95%% "
                        "stratified paired bootstrap interval (B = %d, cases resampled within "
                        "cells); * marks an interval excluding zero.",
                        run.cases_total, run.shared.size(), run.no_region, run.failed,
                        run.scores.begin()->second.aggregate.cells, run.plan.min_cases,
                        options.baseline, options.bootstrap_resamples);
  if (!d.varying_cells.empty()) {
    md += " Cells contributing variance to the Viol. interval:";
    for (const auto& [m, k] : d.varying_cells) {
      absl::StrAppendFormat(&md, " %s %d of %d;", m, k, run.plan.macro_cells);
    }
    md.back() = '.';
  }
  return md + "\n\n";
}

// Markdown: the difficulty of the evaluated cases beside the paper's (issue 16, item 2).
std::string DifficultySection(const Difficulty& d,
                              const std::map<std::string, MethodScores>& scores) {
  const auto bon = scores.find("bon");
  const std::string bon_viol =
      bon == scores.end()
          ? std::string("– (bon not scored)")
          : absl::StrFormat("%.1f %%", 100 * At(bon->second.aggregate.macro, Metric::kViol));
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

// Tables 1 and 2 of the paper: the rows of the methods that were scored.
std::string MainTables(const ScoredRun& run, const Differences& d) {
  using Rows = std::vector<std::pair<std::string, std::string>>;  // label, method
  auto rows = [&](const Rows& labelled) {
    std::string md;
    for (const auto& [label, m] : labelled) {
      if (run.scores.count(m)) {
        md += TableRow(label, run.scores.at(m).aggregate.macro, Find(d.vs_baseline, m));
      }
    }
    return md;
  };
  return absl::StrCat("## Table 1: main comparison (same generator)\n\n", kTableHeader,
                      rows({{"single (mixed instruction)", "single"},
                            {"best-of-N (decomposed)", "bon"},
                            {"ours: BoN + steering (full)", "full"}}),
                      "\n## Table 2: ablation\n\n", kTableHeader,
                      rows({{"BoN", "bon"},
                            {"+ CFG", "cfg"},
                            {"+ CFG + SMC (η = 0)", "smc"},
                            {"+ CFG + SMC + churn (full)", "full"}}));
}

// Settings outside the paper's tables (e.g. full@refine=off, full@margin=20).
std::string OtherSettingsSection(const ScoredRun& run, const ReportOptions& options,
                                 const Differences& d) {
  std::string rows;
  const std::vector<std::string> swept = SweepMethods();
  for (const auto& m : run.methods) {
    if (m.find('@') != std::string::npos &&
        std::find(swept.begin(), swept.end(), m) == swept.end()) {
      rows += TableRow(m, run.scores.at(m).aggregate.macro, Find(d.vs_baseline, m));
    }
  }
  if (rows.empty()) return "";
  return "\n## Other settings (differences to `" + options.baseline + "`)\n\n" + kTableHeader +
         rows;
}

std::string ExtrasSection(const ScoredRun& run, const Differences& d) {
  std::string md =
      "\n## Extras (DexGYS columns, micro over the evaluated cases)\n\n"
      "| Method | penetration (mm, mean) | Hit (%) | Contact (%) | Stable (%) | diversity t (cm) / "
      "R (°) / q (°) | final particles within τ_v of F (%, macro, Δ to the baseline) | "
      "particle spread (mm, macro) | "
      "sampler time (s, mean) |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : run.methods) {
    const MethodScores& ms = run.scores.at(m);
    const auto& a = ms.aggregate.micro;
    const auto& macro = ms.aggregate.macro;
    const Intervals* vs = Find(d.vs_baseline, m);
    const std::string particle_viol =
        Pct(At(macro, Metric::kParticleViol)) + (vs != nullptr && vs->count(Metric::kParticleViol)
                                                     ? Difference(vs, Metric::kParticleViol)
                                                     : std::string());
    md += absl::StrFormat("| %s | %.1f | %s | %s | %s | %.2f / %.1f / %.1f | %s | %s | %.2f |\n", m,
                          1000 * At(a, Metric::kPenetration), Pct(At(a, Metric::kHit)),
                          Pct(At(a, Metric::kContact)), Pct(At(a, Metric::kStable)),
                          ms.diversity_translation_cm, ms.diversity_rotation_deg,
                          ms.diversity_joints_deg, particle_viol,
                          Mm(At(macro, Metric::kParticleSpread)), ms.mean_sample_s);
  }
  return md;
}

std::string ExecutabilitySection(const ScoredRun& run) {
  std::string md = absl::StrFormat(
      "\n## Executability (physics: FCL against the mesh, limit %.0f mm; micro)\n\n"
      "| Method | validated | penetration median / p90 (mm) | under the limit (%%) | Stable (%%) | "
      "validations per request | refinement time (s, mean) |\n|---|---|---|---|---|---|---|\n",
      1000 * physics::kPenetrationThreshold_m);
  for (const auto& m : run.methods) {
    const MethodScores& ms = run.scores.at(m);
    const auto& pen = ms.physics_penetration_m;
    const auto under_limit = std::count_if(
        pen.begin(), pen.end(), [](float v) { return v < physics::kPenetrationThreshold_m; });
    const double under = pen.empty() ? std::nan("") : static_cast<double>(under_limit) / pen.size();
    md += absl::StrFormat("| %s | %d | %.1f / %.1f | %s | %s | %.2f | %.3f |\n", m, pen.size(),
                          1000 * Quantile(pen, 0.5), 1000 * Quantile(pen, 0.9), Pct(under),
                          Pct(At(ms.aggregate.micro, Metric::kStable)), ms.mean_physics_tries,
                          ms.mean_refine_s);
  }
  return md;
}

std::string MicroSection(const ScoredRun& run) {
  std::string md = absl::StrCat("\n## Micro averages\n\n", kTableHeader);
  for (const auto& m : run.methods) md += TableRow(m, run.scores.at(m).aggregate.micro, nullptr);
  return md;
}

// Markdown and JSON: macro Viol and CSR over seeds, mean ± σ (issue 16, item 5), and which
// differences to the baseline are under the larger σ of the two.
std::string SeedSection(const std::map<std::string, std::vector<MethodScores>>& by_seed,
                        const std::vector<int>& seeds, const std::string& baseline,
                        nlohmann::json* results) {
  std::map<std::string, std::map<Metric, MeanSigma>> spread;
  // The paper's σ rows are Viol. and CSR; TSR is added because physics makes it the noisiest here.
  constexpr Metric kSpread[] = {Metric::kViol, Metric::kCsr, Metric::kTsr};
  for (const auto& [m, runs] : by_seed) {
    for (Metric metric : kSpread) {
      std::vector<double> v;
      for (const MethodScores& r : runs) v.push_back(At(r.aggregate.macro, metric));
      spread[m][metric] = MeanAndSigma(v);
      (*results)["seeds"][m][scores::MetricName(metric)] = {{"mean", spread[m][metric].mean},
                                                            {"sigma", spread[m][metric].sigma},
                                                            {"runs", spread[m][metric].n}};
    }
  }
  std::string md = absl::StrFormat(
      "## Run-to-run variance (seeds %s)\n\nMacro over the same cells; mean ± σ (sample standard "
      "deviation over seeds). A difference to `%s` smaller than the larger σ of the two is "
      "marked ≈ (within the seed floor).\n\n"
      "| Method | runs | Viol. (%%) | CSR (%%) | TSR (%%) |\n|---|---|---|---|---|\n",
      absl::StrJoin(seeds, ","), baseline);
  const auto base = spread.find(baseline);
  for (const auto& [m, per_metric] : spread) {
    std::string cells[std::size(kSpread)];
    int k = 0;
    for (Metric metric : kSpread) {
      const MeanSigma& s = per_metric.at(metric);
      cells[k] = absl::StrFormat("%.1f ± %.1f", 100 * s.mean, 100 * s.sigma);
      if (m != baseline && base != spread.end()) {
        const MeanSigma& b = base->second.at(metric);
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

// Markdown: every cell's size and fate under the cell-size rule (eval_stats.h).
std::string CellSizeSection(const CellPlan& plan) {
  std::string md = absl::StrFormat(
      "## Cell sizes (floor %d cases)\n\nCells under the floor are pooled per category into "
      "`<category>/(merged)`; a pool still under the floor is dropped from the macro averages "
      "(micro keeps every case). %d macro cells; %d cases outside the macro averages.\n\n"
      "| cell | n | fate | averaged in |\n|---|---|---|---|\n",
      plan.min_cases, plan.macro_cells, plan.dropped_cases);
  for (const CellFate& f : plan.cells) {
    md += absl::StrFormat("| %s | %d | %s | %s |\n", f.cell, f.cases, CellFateName(f.kind),
                          f.macro_cell.empty() ? "–" : f.macro_cell);
  }
  return md;
}

// Viol. and CSR of every method in every cell of the evaluated cases (before the cell plan);
// the per-cell figure reads this table.
std::string PerCellSection(const ScoredRun& run) {
  std::string md = "\n## Per cell (Viol. / CSR, %)\n\n| cell | n |";
  for (const auto& m : run.methods) md += " " + m + " |";
  md += "\n|---|---|";
  for (size_t i = 0; i < run.methods.size(); ++i) md += "---|";
  md += "\n";
  std::map<std::string, std::vector<int>> cell_rows;
  const auto& first = run.scores.at(run.methods[0]).cases;
  for (int i = 0; i < static_cast<int>(first.size()); ++i) cell_rows[first[i].cell].push_back(i);
  for (const auto& [cell, idx] : cell_rows) {
    md += absl::StrCat("| ", cell, " | ", idx.size(), " |");
    for (const auto& m : run.methods) {
      double v = 0, s = 0;
      for (int i : idx) {
        v += run.scores.at(m).cases[i].score.viol;
        s += run.scores.at(m).cases[i].score.csr;
      }
      md += absl::StrFormat(" %.0f / %.0f |", 100 * v / idx.size(), 100 * s / idx.size());
    }
    md += "\n";
  }
  return md;
}

}  // namespace

Report MakeReport(const ScoredRun& run, const ReportOptions& options) {
  Report report;
  nlohmann::json& results = report.results;
  results = RunJson(run);
  for (const auto& m : run.methods) results["methods"][m] = MethodJson(run.scores.at(m));
  const Differences d = Bootstrap(run, options, &results);
  std::map<std::string, const std::vector<scores::ScoredCase>*> macro_cases;
  for (const auto& [m, ms] : run.scores) macro_cases[m] = &ms.macro_cases;
  const std::string churn_md =
      ChurnCheckSection(macro_cases, options.bootstrap_resamples, &results);
  const std::string seed_md = run.by_seed.empty()
                                  ? std::string()
                                  : SeedSection(run.by_seed, run.seeds, options.baseline, &results);
  const std::string sweeps_md = SweepTablesSection(
      [&](const SweepRow& r) {
        return TableRow(r.label, run.scores.at(r.method).aggregate.macro,
                        Find(d.vs_full, r.method));
      },
      [&](const std::string& m) { return run.scores.count(m) > 0; }, &results);
  report.markdown =
      absl::StrCat(Intro(run, options, d), DifficultySection(run.difficulty, run.scores),
                   MainTables(run, d), sweeps_md, churn_md, OtherSettingsSection(run, options, d),
                   ExtrasSection(run, d), ExecutabilitySection(run), MicroSection(run), "\n",
                   seed_md, CellSizeSection(run.plan), PerCellSection(run));
  return report;
}

}  // namespace negrasp::eval
