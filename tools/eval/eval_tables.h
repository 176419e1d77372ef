#pragma once
// The paper's sweep tables as negrasp-eval methods, and the churn equivalence check (issue 16,
// item 6). Each block varies one axis with every other knob at the final configuration (`full`
// at the defaults of common/steering/steering_config.h), as the paper's Table 3 (resampling
// schedule R, guidance weight w) and its appendix Table 5 (N, λ, η, gate, window, τ, δ) do.
//
//   for (const SweepTable& t : PaperSweepTables()) for (const SweepBlock& b : t.blocks) ...
//   std::vector<std::string> methods = SweepMethods();  // what --sweeps adds to --methods
//
// The churn check (paper, Appendix "Churn strength"): with guidance and resampling off (`bon`),
// each η > 0 is compared against η = 0. Churn preserves the per-step marginals only up to
// discretisation error, so an η that changes compliance, success or the particles' dispersion
// beyond the margins below distorts the distribution rather than steering it. The margins were
// fixed before the first run (session 8) and are not to be moved after looking at results.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/scores/scores.h"
#include "nlohmann/json.hpp"

namespace negrasp::eval {

struct SweepRow {
  std::string label;   // "w = 2", "R = {10, 20} (final)"
  std::string method;  // negrasp-eval method string; "full" for the final configuration
};

struct SweepBlock {
  std::string axis;  // "Schedule R (at w = 4)"
  std::vector<SweepRow> rows;
};

struct SweepTable {
  std::string title;
  std::vector<SweepBlock> blocks;
};

// Table 3 and Table 5 of the paper, each block holding the final configuration's row.
const std::vector<SweepTable>& PaperSweepTables();

// The churn check's rows: bon at η = 0 (plain `bon`), then bon@eta=... for the paper's η values.
const std::vector<SweepRow>& ChurnCheckRows();

// Every method of the tables and the churn check except `full` and `bon`, in table order, each
// once: what --sweeps adds to --methods.
std::vector<std::string> SweepMethods();

// Pre-registered equivalence margins of the churn check: the 90 % paired interval (two one-sided
// tests at 5 %) of the difference to η = 0 must lie inside ± margin.
struct EquivalenceMargins {
  double viol = 0.02;        // macro Viol., absolute (2 points)
  double csr = 0.03;         // macro CSR, absolute
  double tsr = 0.03;         // macro TSR, absolute
  double spread_rel = 0.10;  // macro particle spread, relative to η = 0's
};
inline constexpr double kEquivalenceConfidence = 0.90;

struct EquivalenceTest {
  scores::Metric metric;
  scores::BootstrapInterval interval;  // at kEquivalenceConfidence
  double margin = 0;                   // absolute, in the metric's units
  bool equivalent = false;             // interval inside [-margin, +margin]
  bool distorted = false;              // interval wholly beyond +margin or -margin
  // Neither: the interval straddles a margin, so the cases cannot tell (too few for the margin).
};

// The verdict of one η over its tests: equivalent on every metric ("passes"), distorted on at
// least one ("fails"), else "inconclusive".
enum class EquivalenceVerdict { kPasses, kFails, kInconclusive };
EquivalenceVerdict Verdict(const std::vector<EquivalenceTest>& tests);
const char* VerdictName(EquivalenceVerdict v);

// The churn check of `other` against `base` (η = 0) on the same cases in the same order, one
// test per metric (Viol., CSR, TSR, particle spread). A metric that is not finite on `base`
// (no physics, no particles) is left out.
std::vector<EquivalenceTest> CheckEquivalence(const std::vector<scores::ScoredCase>& base,
                                              const std::vector<scores::ScoredCase>& other,
                                              const EquivalenceMargins& margins, int resamples,
                                              uint64_t seed);

// Markdown of the sweep tables present in a run: one table per paper table, one sub-header per
// block, a row per setting for which `scored` holds, rendered by `row`; blocks with no scored row
// but the final one are left out. Also records the layout in (*results)["sweep_tables"] for
// tools/eval/plot_results.py.
std::string SweepTablesSection(const std::function<std::string(const SweepRow&)>& row,
                               const std::function<bool(const std::string&)>& scored,
                               nlohmann::json* results);

// Markdown and JSON ((*results)["churn_check"]) of the churn equivalence check for the rows of
// ChurnCheckRows() that were scored; `macro_cases` holds each method's cases with the cell plan
// applied. Empty when bon or every churned row is missing.
std::string ChurnCheckSection(
    const std::map<std::string, const std::vector<scores::ScoredCase>*>& macro_cases, int resamples,
    nlohmann::json* results);

}  // namespace negrasp::eval
