// GenerateNegGrasp (instructions.h): one split's negated instructions under the paper's
// explicit-negative filter, 4-gram dedup and expression cap; the filter and the similarity.

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "common/instructions/instructions.h"
#include "common/instructions/internal/writing.h"
#include "common/text/negation_vocabulary.h"
#include "common/text/text.h"

namespace negrasp::instructions {

using internal::ChooseMention;
using internal::Clauses;
using internal::ContainsSequence;
using internal::ReasonsFor;
using internal::Rng;
using internal::TargetParts;
using internal::Words;
using text::FirstNegationCue;

namespace {
using GramSet = std::unordered_set<std::string>;
GramSet FourGrams(std::string_view text);
double Jaccard(const GramSet& ga, const GramSet& gb);
}  // namespace

namespace {

// The split's running state: how often each expression was accepted, and the accepted
// sentences of each (category, forbidden part) group as 4-gram sets.
struct SplitState {
  std::vector<int> usage;
  std::map<std::pair<std::string, std::string>, std::vector<GramSet>> groups;
  double cap_count = 0.0;  // the expression cap as a count of the split's requests.
};

// Random choice weighted towards rarely used expressions, among those still under the 25 %
// cap of Appendix "Datasets" measured against the split size; the least used when none is.
// Drops can still push a share over the cap: EnforceCap enforces it exactly.
int PickExpression(const SplitState& state, Rng* rng, int avoid) {
  const int num_expr = static_cast<int>(state.usage.size());
  std::vector<int> candidates;
  std::vector<double> weights;
  double total = 0.0;
  for (int e = 0; e < num_expr; ++e) {
    if (e == avoid) continue;
    if (state.usage[e] + 1 > state.cap_count) continue;
    candidates.push_back(e);
    weights.push_back(1.0 / (1.0 + state.usage[e]));
    total += weights.back();
  }
  if (candidates.empty()) {
    int best = avoid == 0 ? 1 : 0;
    for (int e = 0; e < num_expr; ++e) {
      if (e != avoid && state.usage[e] < state.usage[best]) best = e;
    }
    return best;
  }
  double x = rng->Real() * total;
  for (size_t k = 0; k < candidates.size(); ++k) {
    x -= weights[k];
    if (x <= 0.0) return candidates[k];
  }
  return candidates.back();
}

bool TooSimilar(const GramSet& grams, const std::vector<GramSet>& group, double max_similarity) {
  for (const GramSet& other : group) {
    if (Jaccard(grams, other) > max_similarity) return true;
  }
  return false;
}

// One case: up to max_attempts sentences, the first that names the forbidden part with a cue
// and is not too close to an accepted sentence of its group; nullopt when none is.
std::optional<NegatedInstruction> WriteCase(const NegatedRequest& req, uint64_t seed,
                                            const NegGraspOptions& options,
                                            const SentenceWriter& writer, SplitState* state,
                                            NegGraspStats* stats) {
  Rng rng(seed);
  const std::vector<std::string> mentions = PartMentions(req.facts.category, req.forbidden_part);
  int forbidden_idx = -1;
  for (size_t k = 0; k < req.facts.part_names.size(); ++k) {
    if (req.facts.part_names[k] == req.forbidden_part) forbidden_idx = static_cast<int>(k);
  }
  const bool want_reason = rng.Chance(options.reason_share);
  const std::vector<std::string> reasons = ReasonsFor(req.facts.category, req.forbidden_part);
  const bool want_target = rng.Chance(options.target_share);
  std::vector<std::string> targets;
  if (want_target) {
    for (int p : TargetParts(req.facts, forbidden_idx)) targets.push_back(req.facts.part_names[p]);
  }
  int expression = PickExpression(*state, &rng, -1);
  auto& group = state->groups[{req.facts.category, req.forbidden_part}];
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    // Every few attempts try another expression: its wording may be less crowded.
    if (attempt > 0 && attempt % std::max(1, options.max_attempts / 8) == 0) {
      expression = PickExpression(*state, &rng, expression);
    }
    Directive d;
    d.request = &req;
    d.tone = rng.Pick(Tones());
    d.clause_order = rng.Pick(ClauseOrders());
    d.expression = expression;
    d.want_reason = want_reason;
    d.reason = want_reason ? rng.Pick(reasons) : "";
    d.target_parts = targets;
    d.forbidden_mention = ChooseMention(req.facts.category, req.forbidden_part, &rng);
    d.seed = rng.Next();
    std::optional<std::string> text = writer(d);
    ++stats->attempts;
    if (!text.has_value() || text->empty()) continue;
    std::vector<std::string> check = mentions;
    check.push_back(d.forbidden_mention);
    if (!HasExplicitNegativeNaming(*text, check)) {
      ++stats->rejected_filter;
      continue;
    }
    GramSet grams = FourGrams(*text);
    if (TooSimilar(grams, group, options.max_similarity)) {
      ++stats->rejected_similar;
      continue;
    }
    group.push_back(std::move(grams));
    ++state->usage[expression];
    NegatedInstruction out;
    out.text = *text;
    out.forbidden_part = req.forbidden_part;
    out.target_parts = targets;
    out.tone = d.tone;
    out.clause_order = d.clause_order;
    out.expression = AvoidanceExpressions()[expression].id;
    out.has_reason = want_reason;
    return out;
  }
  return std::nullopt;
}

// Enforces the cap: drops the latest cases of an over-used expression (rare by construction).
void EnforceCap(double expression_cap, SplitState* state, NegGraspResult* result) {
  const auto& expressions = AvoidanceExpressions();
  for (bool changed = true; changed;) {
    changed = false;
    int accepted = 0;
    for (const auto& r : result->instructions) accepted += r.has_value();
    if (accepted < 4) break;
    const double limit = expression_cap * accepted;
    for (size_t e = 0; e < state->usage.size() && !changed; ++e) {
      if (state->usage[e] <= limit) continue;
      for (size_t i = result->instructions.size(); i-- > 0;) {
        if (result->instructions[i] && result->instructions[i]->expression == expressions[e].id) {
          result->instructions[i].reset();
          --state->usage[e];
          ++result->stats.rejected_cap;
          changed = true;
          break;
        }
      }
    }
  }
}

}  // namespace

NegGraspResult GenerateNegGrasp(const std::vector<NegatedRequest>& requests,
                                const NegGraspOptions& options) {
  NegGraspResult result;
  result.instructions.resize(requests.size());
  result.stats.requested = static_cast<int>(requests.size());
  const SentenceWriter writer = options.writer ? options.writer : SentenceWriter(TemplateWriter);
  SplitState state;
  state.usage.assign(AvoidanceExpressions().size(), 0);
  state.cap_count = options.expression_cap * static_cast<double>(requests.size());
  for (size_t i = 0; i < requests.size(); ++i) {
    result.instructions[i] = WriteCase(requests[i], options.seed * text::kFnv1aPrime + i, options,
                                       writer, &state, &result.stats);
    if (!result.instructions[i].has_value()) ++result.stats.dropped;
  }
  EnforceCap(options.expression_cap, &state, &result);
  for (const auto& r : result.instructions) result.stats.accepted += r.has_value();
  return result;
}

bool HasExplicitNegativeNaming(std::string_view text,
                               const std::vector<std::string>& part_mentions) {
  std::vector<std::vector<std::string>> parts;
  for (const auto& p : part_mentions) {
    std::vector<std::string> w = Words(p);
    if (!w.empty()) parts.push_back(std::move(w));
  }
  for (const std::string& clause : Clauses(text)) {
    const std::vector<std::string> words = Words(clause);
    if (FirstNegationCue(words).empty()) continue;
    for (const auto& p : parts) {
      if (ContainsSequence(words, p)) return true;
    }
  }
  return false;
}

namespace {
using GramSet = std::unordered_set<std::string>;
GramSet FourGrams(std::string_view text) {
  auto grams = [](std::string_view text) {
    const std::vector<std::string> w = Words(text);
    std::unordered_set<std::string> out;
    if (w.empty()) return out;
    if (w.size() < 4) {
      std::string all;
      for (const auto& x : w) all += x + " ";
      out.insert(all);
      return out;
    }
    for (size_t i = 0; i + 4 <= w.size(); ++i) {
      out.insert(w[i] + " " + w[i + 1] + " " + w[i + 2] + " " + w[i + 3]);
    }
    return out;
  };
  return grams(text);
}

double Jaccard(const GramSet& ga, const GramSet& gb) {
  if (ga.empty() && gb.empty()) return 1.0;
  if (ga.empty() || gb.empty()) return 0.0;
  size_t inter = 0;
  for (const auto& g : ga) inter += gb.count(g);
  const size_t uni = ga.size() + gb.size() - inter;
  return static_cast<double>(inter) / static_cast<double>(uni);
}
}  // namespace

double FourGramSimilarity(std::string_view a, std::string_view b) {
  return Jaccard(FourGrams(a), FourGrams(b));
}

}  // namespace negrasp::instructions
