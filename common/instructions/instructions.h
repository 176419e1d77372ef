#pragma once
// Instruction writers for the grasp dataset: positive DexGYS-style commands from a grasp's
// contact record, and NegGrasp negated commands by the paper's protocol (Appendix "Datasets",
// step 3-4): randomized directives over 5 tones × 3 clause orders × 12 avoidance expressions,
// a brief reason in about 15 % of cases, a target part named in about three quarters, a filter
// that keeps only sentences with an explicit negative naming the forbidden part, deduplication
// by word 4-gram similarity ≤ 0.55 within each (category, forbidden part) group (regenerating
// otherwise), and a cap of 25 % of the split for every avoidance expression.
//
//   GraspFacts facts{"mug", {"mug_body", "mug_handle"}, link_contact_part, {0}};
//   PositiveInstruction p = WritePositive(facts, /*seed=*/7);
//   std::vector<NegatedRequest> requests = {{facts, "mug_handle", 0.026f}};
//   NegGraspResult r = GenerateNegGrasp(requests, NegGraspOptions{});
//   // r.instructions[0]->text: "Hold the mug by its body, but never touch the handle."
//
// The default writer is template based and deterministic for a seed. An LLM writer can be
// plugged in through NegGraspOptions::writer (it receives the same directive the paper's prompt
// carries); the filter, dedup and cap still apply to whatever it writes.
//
// The public tables (Tones(), ClauseOrders(), AvoidanceExpressions(), NegationCues()) are the
// source of truth the parser's tests build their tables from.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/hand/pose_layout.h"

namespace negrasp::instructions {

using hand::kNumLinks;  // docs/reference.md link order (common/hand LinkIndex).

// ---- Public tables ----
// The five tones: "plain", "polite", "casual", "firm", "technical".
const std::vector<std::string>& Tones();
// The three clause orders: "negation_first", "negation_last", "negation_only" (the prohibition
// embedded in the single grasp clause, e.g. "Lift the mug without touching the handle").
const std::vector<std::string>& ClauseOrders();

// One of the twelve avoidance expressions.
struct AvoidanceExpression {
  std::string id;      // e.g. "never_touch".
  std::string phrase;  // canonical wording, e.g. "never touch" ("leave ... alone" for split ones).
  // Stand-alone imperative clauses, "{part}" marks the part mention: "never touch the {part}".
  std::vector<std::string> clauses;
  // Continuations of a grasp clause: "while avoiding the {part}", "without touching the {part}".
  std::vector<std::string> embedded;
};
const std::vector<AvoidanceExpression>& AvoidanceExpressions();
// Index of an expression id in AvoidanceExpressions(), or -1.
int ExpressionIndex(std::string_view id);

// Negative cues the filter accepts: the negative phrases of the shared table
// (common/text/negation_vocabulary.h, the one list the parser reads too): "not", "never", "avoid",
// "without", "don't", "except", "refrain", "away from", "clear of", "leave ... alone", ...
const std::vector<std::string>& NegationCues();
// The four DexGYS action intents (action_id 1..4): "use", "hold", "lift", "hand over".
const std::vector<std::string>& Intents();

// ---- Inputs ----
// What a writer may state about one grasp: its measured contact record.
struct GraspFacts {
  std::string category;                 // ontology category name, e.g. "mug".
  std::vector<std::string> part_names;  // the object's part names (ontology names).
  // Per link (docs/reference.md order): index into part_names of the part it touches, -1 for none.
  std::array<int, kNumLinks> link_contact_part{};
  std::vector<int> touched_parts;  // parts within 4 mm, indices into part_names.
};

// Phrases that name `part_name` of `category`: the ontology display name first, then synonyms
// that are unambiguous within the category. Falls back to the name with the noun stripped.
std::vector<std::string> PartMentions(std::string_view category, std::string_view part_name);
// "the thumb and index finger", "all five fingers", "the palm and the thumb", or "" when no link
// touches one of `parts` (indices into facts.part_names; empty = any part).
std::string FingerPhrase(const GraspFacts& facts, const std::vector<int>& parts);

// ---- Positive (DexGYS-style) ----
struct PositiveInstruction {
  std::string text;
  std::vector<std::string> target_parts;  // part names the text directs the hand to.
  std::string intent;                     // one of Intents().
};
// Deterministic for (facts, seed).
PositiveInstruction WritePositive(const GraspFacts& facts, uint64_t seed);

// ---- Negated (NegGrasp) ----
struct NegatedRequest {
  GraspFacts facts;            // the reference compliant grasp.
  std::string forbidden_part;  // ontology part name; the grasp keeps > 10 mm from it.
  float avoid_margin_m = 0.f;  // that grasp's clearance from the forbidden part.
};

// The randomized writing directive of one attempt (the paper's prompt placeholders).
struct Directive {
  const NegatedRequest* request = nullptr;
  std::string tone;
  std::string clause_order;
  int expression = 0;  // index into AvoidanceExpressions().
  bool want_reason = false;
  std::string reason;                     // suggested reason when want_reason, e.g. "it is hot".
  std::vector<std::string> target_parts;  // where to grasp; empty = do not name a target.
  std::string forbidden_mention;          // the words to use for the forbidden part.
  uint64_t seed = 0;                      // for the writer's own choices.
};
// A writer turns a directive into one sentence (std::nullopt = give up on this attempt).
using SentenceWriter = std::function<std::optional<std::string>(const Directive&)>;
// The built-in template writer.
std::optional<std::string> TemplateWriter(const Directive& directive);

struct NegGraspOptions {
  uint64_t seed = 0;
  double reason_share = 0.15;    // Appendix "Datasets": 15 % state a reason.
  double target_share = 0.75;    // "roughly three quarters" name where to grasp.
  double max_similarity = 0.55;  // 4-gram similarity bound within a (category, part) group.
  double expression_cap = 0.25;  // no expression above a quarter of the split.
  int max_attempts = 40;         // regenerations before a case is dropped.
  SentenceWriter writer;         // empty = TemplateWriter.
};

struct NegatedInstruction {
  std::string text;
  std::string forbidden_part;
  std::vector<std::string> target_parts;
  std::string tone;
  std::string clause_order;
  std::string expression;  // AvoidanceExpression::id.
  bool has_reason = false;
};

struct NegGraspStats {
  int requested = 0;
  int accepted = 0;
  int attempts = 0;          // sentences written in all.
  int rejected_filter = 0;   // attempts discarded by the explicit-negative filter.
  int rejected_similar = 0;  // attempts discarded by the 4-gram dedup.
  int rejected_cap = 0;      // cases dropped to keep an expression under the cap.
  int dropped = 0;           // cases with no acceptable sentence after max_attempts.
};

struct NegGraspResult {
  // One entry per request, in order; std::nullopt for a dropped case.
  std::vector<std::optional<NegatedInstruction>> instructions;
  NegGraspStats stats;
};
// Generates one split's instructions (the cap and dedup are per call: call once per split).
// Deterministic for (requests, options.seed) with the template writer.
NegGraspResult GenerateNegGrasp(const std::vector<NegatedRequest>& requests,
                                const NegGraspOptions& options);

// ---- A second writer for the test split (issue 16) ----
// FamilyWriter writes the same directive in sentence families the template writer never uses
// and the rule parser (services/parser) was not written against, so the parser can be scored on
// phrasings it has not seen. The families (HeldOutFamilies()):
//   negation_before_part  the cue leads, the part follows elliptically: "Not the handle: hold
//                         the mug by the body."
//   passive               "The handle must not be touched; the mug is to be held by the body."
//   list                  the allowed parts listed: "Grip the kettle by the body, the lid or the
//                         spout, but not the handle."
//   reason_first          "Since it is hot, do not touch the handle; take the kettle by the body."
//   coreference           "Hold the pan itself, not its handle." ("itself": the object's body)
//   exclusive             "Take the mug only by the body, never by the handle."
// Every sentence carries a cue of the shared vocabulary next to the part mention, so the paper's
// explicit-negative filter, dedup and cap apply unchanged; the directive's tone and avoidance
// expression are not used (the family fixes the wording), its reason, targets and mention are.
// The training split keeps TemplateWriter.
const std::vector<std::string>& HeldOutFamilies();
// The family FamilyWriter writes `directive` in (drawn from its seed).
const std::string& FamilyOf(const Directive& directive);
std::optional<std::string> FamilyWriter(const Directive& directive);

// The writers by name, for tools that let the caller choose one ("template", "families").
enum class WriterKind { kTemplate, kFamilies };
std::optional<WriterKind> ParseWriterKind(std::string_view name);  // nullopt for other names
SentenceWriter MakeWriter(WriterKind kind);

// ---- Filter and similarity (exposed for tests and statistics) ----
// True when some clause of `text` (split at , ; : . ! ? and dashes) contains a negation cue and
// one of `part_mentions` as whole words.
bool HasExplicitNegativeNaming(std::string_view text,
                               const std::vector<std::string>& part_mentions);
// Jaccard similarity of the sets of lower-cased word 4-grams (punctuation dropped); texts with
// fewer than 4 words use their whole word sequence as one gram.
double FourGramSimilarity(std::string_view a, std::string_view b);

}  // namespace negrasp::instructions
