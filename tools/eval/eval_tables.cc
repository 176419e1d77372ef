#include "tools/eval/eval_tables.h"

#include <cmath>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace negrasp::eval {

// The axes and values of the paper's Table 3 (Sec. 4.5) and Table 5 (Appendix, hyperparameter
// sensitivity), in its order; "full" is the final configuration, the defaults of
// common/steering/steering_config.h. The labels name each row's value for the reader.
const std::vector<SweepTable>& PaperSweepTables() {
  static const auto* tables = new std::vector<SweepTable>{
      {"Table 3: resampling schedule and guidance weight",
       {{"Schedule R (at w = 4)",
         {{"R = {} (n = 0)", "full@R=none"},
          {"R = {5} (n = 1, early)", "full@R=5"},
          {"R = {20} (n = 1, late)", "full@R=20"},
          {"R = {10, 20} (n = 2, final)", "full"},
          {"R = {6, 12, 18} (n = 3)", "full@R=6+12+18"},
          {"R = {5, 10, 15, 20} (n = 4)", "full@R=5+10+15+20"}}},
        {"Guidance w (at R = {10, 20})",
         {{"w = 2", "full@w=2"},
          {"w = 4 (final)", "full"},
          {"w = 6", "full@w=6"},
          {"w = 16", "full@w=16"}}}}},
      {"Table 5: hyperparameter sensitivity",
       {{"Particles N",
         {{"N = 2", "full@N=2"},
          {"N = 4", "full@N=4"},
          {"N = 8", "full@N=8"},
          {"N = 16 (final)", "full"},
          {"N = 32", "full@N=32"}}},
        {"Weight sharpness λ",
         {{"λ = 5", "full@lambda=5"},
          {"λ = 10", "full@lambda=10"},
          {"λ = 20 (final)", "full"},
          {"λ = 50", "full@lambda=50"}}},
        {"Churn strength η",
         {{"η = 0 (deterministic ODE)", "full@eta=0"},
          {"η = 0.05", "full@eta=0.05"},
          {"η = 0.1 (final)", "full"},
          {"η = 0.2", "full@eta=0.2"},
          {"η = 0.3", "full@eta=0.3"}}},
        {"Contact gate (mm)",
         {{"gate = 20", "full@gate=20"},
          {"gate = 50 (final)", "full"},
          {"gate = 100", "full@gate=100"}}},
        {"Guidance window [lo, hi]",
         {{"[0, 12] (early only)", "full@window=0+12"},
          {"[12, 24] (late only)", "full@window=12+24"},
          {"[0, 24] (final)", "full"}}},
        {"Forbidden saturation τ (mm)",
         {{"τ = 8", "full@tau=8"},
          {"τ = 20 (final)", "full"},
          {"τ = 40", "full@tau=40"},
          {"τ = 80", "full@tau=80"}}},
        {"Object saturation δ (mm)",
         {{"δ = 15", "full@delta=15"}, {"δ = 30 (final)", "full"}, {"δ = 60", "full@delta=60"}}}}}};
  return *tables;
}

const std::vector<SweepRow>& ChurnCheckRows() {
  static const auto* rows = new std::vector<SweepRow>{{"η = 0 (reference)", "bon"},
                                                      {"η = 0.05", "bon@eta=0.05"},
                                                      {"η = 0.1", "bon@eta=0.1"},
                                                      {"η = 0.2", "bon@eta=0.2"},
                                                      {"η = 0.3", "bon@eta=0.3"}};
  return *rows;
}

std::vector<std::string> SweepMethods() {
  std::vector<std::string> out;
  std::set<std::string> seen = {"full", "bon"};
  auto add = [&](const std::string& m) {
    if (seen.insert(m).second) out.push_back(m);
  };
  for (const SweepTable& t : PaperSweepTables()) {
    for (const SweepBlock& b : t.blocks) {
      for (const SweepRow& r : b.rows) add(r.method);
    }
  }
  for (const SweepRow& r : ChurnCheckRows()) add(r.method);
  return out;
}

std::vector<EquivalenceTest> CheckEquivalence(const std::vector<scores::ScoredCase>& base,
                                              const std::vector<scores::ScoredCase>& other,
                                              const EquivalenceMargins& margins, int resamples,
                                              uint64_t seed) {
  using scores::Metric;
  std::vector<EquivalenceTest> out;
  const double base_spread = scores::Macro(base, Metric::kParticleSpread);
  const std::pair<Metric, double> tests[] = {
      {Metric::kViol, margins.viol},
      {Metric::kCsr, margins.csr},
      {Metric::kTsr, margins.tsr},
      {Metric::kParticleSpread, margins.spread_rel * base_spread}};
  for (const auto& [metric, margin] : tests) {
    const double reference = scores::Macro(base, metric);
    if (!std::isfinite(reference) || !std::isfinite(scores::Macro(other, metric))) continue;
    // Without physics every case's stable is unknown and TSR is 0 for all: nothing to test.
    if (metric == Metric::kTsr) {
      bool any_physics = false;
      for (const auto& c : base) any_physics = any_physics || c.score.stable >= 0;
      if (!any_physics) continue;
    }
    EquivalenceTest t;
    t.metric = metric;
    t.margin = margin;
    t.interval =
        scores::PairedBootstrap(base, other, metric, resamples, seed, kEquivalenceConfidence);
    t.equivalent = t.interval.low >= -margin && t.interval.high <= margin;
    t.distorted = t.interval.low > margin || t.interval.high < -margin;
    out.push_back(t);
  }
  return out;
}

EquivalenceVerdict Verdict(const std::vector<EquivalenceTest>& tests) {
  bool all = !tests.empty();
  for (const EquivalenceTest& t : tests) {
    if (t.distorted) return EquivalenceVerdict::kFails;
    all = all && t.equivalent;
  }
  return all ? EquivalenceVerdict::kPasses : EquivalenceVerdict::kInconclusive;
}

const char* VerdictName(EquivalenceVerdict v) {
  switch (v) {
    case EquivalenceVerdict::kPasses:
      return "passes";
    case EquivalenceVerdict::kFails:
      return "fails";
    case EquivalenceVerdict::kInconclusive:
      return "inconclusive";
  }
  return "?";
}

std::string SweepTablesSection(const std::function<std::string(const SweepRow&)>& row,
                               const std::function<bool(const std::string&)>& scored,
                               nlohmann::json* results) {
  std::string md;
  nlohmann::json layout = nlohmann::json::array();
  for (const SweepTable& t : PaperSweepTables()) {
    std::string body;
    nlohmann::json jt = {{"title", t.title}, {"blocks", nlohmann::json::array()}};
    for (const SweepBlock& b : t.blocks) {
      int swept = 0;
      for (const SweepRow& r : b.rows) swept += r.method != "full" && scored(r.method);
      if (swept == 0) continue;
      body += absl::StrCat("| *", b.axis, "* | | | | | |\n");
      nlohmann::json jb = {{"axis", b.axis}, {"rows", nlohmann::json::array()}};
      for (const SweepRow& r : b.rows) {
        if (!scored(r.method)) continue;
        body += row(r);
        jb["rows"].push_back({{"label", r.label}, {"method", r.method}});
      }
      jt["blocks"].push_back(jb);
    }
    if (body.empty()) continue;
    md += absl::StrCat(
        "\n## ", t.title,
        "\n\nEach block varies one axis with every other knob at the final configuration "
        "(`full`). In parentheses: the difference to the final configuration with its 95 % "
        "stratified paired interval.\n\n"
        "| Setting | Viol. ↓ (%) | Cont. ↓ (%) | Clear. ↑ (mm) | CSR ↑ (%) | TSR ↑ (%) |\n"
        "|---|---|---|---|---|---|\n",
        body);
    layout.push_back(jt);
  }
  if (!layout.empty()) (*results)["sweep_tables"] = layout;
  return md;
}

std::string ChurnCheckSection(
    const std::map<std::string, const std::vector<scores::ScoredCase>*>& macro_cases, int resamples,
    nlohmann::json* results) {
  using scores::Metric;
  const auto& rows = ChurnCheckRows();
  const auto base = macro_cases.find(rows.front().method);
  if (base == macro_cases.end()) return "";
  const EquivalenceMargins margins;
  std::string body;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto other = macro_cases.find(rows[i].method);
    if (other == macro_cases.end()) continue;
    const std::vector<EquivalenceTest> tests =
        CheckEquivalence(*base->second, *other->second, margins, resamples, 23);
    std::map<Metric, std::string> cell;
    for (const EquivalenceTest& t : tests) {
      const double s = t.metric == Metric::kParticleSpread ? 1000 : 100;  // mm or points
      cell[t.metric] = absl::StrFormat("%+.1f [%+.1f, %+.1f] %s", s * t.interval.difference,
                                       s * t.interval.low, s * t.interval.high,
                                       t.equivalent  ? "≡"
                                       : t.distorted ? "≠"
                                                     : "?");
      (*results)["churn_check"][rows[i].method][scores::MetricName(t.metric)] = {
          {"difference", t.interval.difference},
          {"low", t.interval.low},
          {"high", t.interval.high},
          {"margin", t.margin},
          {"equivalent", t.equivalent},
          {"distorted", t.distorted}};
    }
    const EquivalenceVerdict verdict = Verdict(tests);
    (*results)["churn_check"][rows[i].method]["verdict"] = VerdictName(verdict);
    std::string cells;
    for (Metric m : {Metric::kViol, Metric::kCsr, Metric::kTsr, Metric::kParticleSpread}) {
      cells += absl::StrCat(" ", cell.count(m) ? cell[m] : "–", " |");
    }
    body += absl::StrCat(
        "| ", rows[i].label, " |", cells, " ",
        verdict == EquivalenceVerdict::kPasses ? "**passes**" : VerdictName(verdict), " |\n");
  }
  if (body.empty()) return "";
  const double base_spread_mm = 1000 * scores::Macro(*base->second, Metric::kParticleSpread);
  return absl::StrFormat(
      "\n## Churn equivalence check (guidance and resampling off)\n\n"
      "`bon` with churn at each η against η = 0 (`bon`), on the same cases and seeds: churn "
      "preserves the per-step marginals only up to discretisation error, so a change beyond the "
      "margins is distortion, not steering (paper, Appendix, churn strength). Each cell: the "
      "difference with its %.0f %% stratified paired interval; ≡ when the interval lies inside "
      "the pre-registered margin (Viol. ± %.0f, CSR ± %.0f, TSR ± %.0f points, particle spread "
      "± %.0f %% of η = 0's %.1f mm; tools/eval/eval_tables.h), ≠ when it lies wholly beyond "
      "it, ? when it straddles it (too few cases to tell). An η passes when every metric is ≡, "
      "fails when one is ≠, and is inconclusive otherwise. A metric missing from a row was not "
      "measurable (no physics).\n\n"
      "| η | Δ Viol. (points) | Δ CSR | Δ TSR | Δ particle spread (mm) | verdict |\n"
      "|---|---|---|---|---|---|\n%s",
      100 * kEquivalenceConfidence, 100 * margins.viol, 100 * margins.csr, 100 * margins.tsr,
      100 * margins.spread_rel, base_spread_mm, body);
}

}  // namespace negrasp::eval
