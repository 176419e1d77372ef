#pragma once
// Local validation of an LLM parser reply (Appendix "LLM Instruction Parser": "validated for
// lowercase snake_case names without repeated words"), plus the checks the issue adds: the JSON
// shape, the vocabulary is a set, a forbidden part names a real entry, a part named as where to
// grasp is never forbidden, the rewrite carries no negation cue, and a negation the rule cue
// finder sees in the instruction is either tied to a forbidden part or listed in "unresolved"
// (negation_dropped) unless the rule parser too reads it as an outcome ("avoid dropping it"). A
// server that honours the schema passes the shape checks by construction; one that does not is
// caught here.
//
//   ReplyContext ctx{"mug", "Grasp the mug by the body but never touch the handle.",
//                    {"mug_body", "mug_handle"}, &rules};
//   std::string reason;
//   absl::StatusOr<ValidatedReply> v = ValidateReply(content, ctx, &reason);
//   // !v.ok(): reason is a metrics label ("invalid_json", "repeated_word", ...) and the message
//   // is what the retry appends for the model.

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "services/parser/parse_result.h"
#include "services/parser/rule_parser.h"

namespace negrasp::parser {

struct ReplyContext {
  std::string category;                 // as sent to the model.
  std::string instruction;              // the raw instruction.
  std::vector<std::string> vocabulary;  // ontology names; empty for an unknown category.
  const RuleParser* rules = nullptr;    // finds the parts named as targets; may be null.
};

struct ValidatedReply {
  std::string positive_instruction;
  std::vector<PartFlag> parts;                 // in the model's order.
  std::vector<UnresolvedNegation> unresolved;  // the model's "unresolved" (absent = none).
};

// The failure reasons, as metric label values.
inline constexpr const char* kReplyFailureReasons[] = {
    "invalid_json",        "schema",           "not_snake_case",
    "repeated_word",       "duplicate_part",   "unknown_part",
    "forbidden_unnamed",   "forbidden_target", "empty_rewrite",
    "negation_in_rewrite", "negation_dropped"};

// INVALID_ARGUMENT with a message for the model on failure; `*reason` gets the label.
absl::StatusOr<ValidatedReply> ValidateReply(std::string_view content, const ReplyContext& context,
                                             std::string* reason);

// True for lowercase snake_case: [a-z][a-z0-9]*(_[a-z0-9]+)*.
bool IsSnakeCase(std::string_view name);
// The first word that occurs twice in a snake_case name, or "".
std::string RepeatedWord(std::string_view name);

}  // namespace negrasp::parser
