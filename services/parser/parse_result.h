#pragma once
// ParseResult: what the instruction parser hands to the rest of the pipeline (paper Sec. 3.2).
//
// `positive_instruction` is prompt A, the only text the generator conditions on; `parts` is the
// object's complete part vocabulary with forbidden flags, which grounding receives whole (Find3D
// scores a closed set); `prompt_b` names the first forbidden part affirmatively ("Grasp the mug by
// the handle") because a generator trained without negation reads an avoidance sentence as one
// more place to grasp. It is a plain value type, the same for the rule and the LLM backend.

#include <string>
#include <vector>

namespace negrasp::parser {

struct PartFlag {
  std::string name;  // {object_noun}_{part}, lowercase snake_case, e.g. "mug_handle".
  bool forbidden = false;
  bool operator==(const PartFlag& o) const { return name == o.name && forbidden == o.forbidden; }
};

// A negation the parser saw but could not tie to a part of the vocabulary. It is reported, never
// dropped: the gateway refuses to grasp while one is left unless the caller accepts the risk.
struct UnresolvedNegation {
  std::string phrase;  // the negated clause as written, e.g. "do not press the trigger".
  std::string reason;  // one of kUnresolvedReasons.
  std::string part;    // for "unknown_part": the words that name the missing part ("trigger").
  bool operator==(const UnresolvedNegation& o) const {
    return phrase == o.phrase && reason == o.reason && part == o.part;
  }
};

// Why a negation is unresolved:
//   unknown_part     it names a part the category's vocabulary lacks ("the trigger" on a mug);
//   no_part          it names no part at all, or an "it" with no antecedent part;
//   ambiguous_scope  a negation cue the grammar could not scope to any words.
inline constexpr const char* kUnresolvedReasons[] = {"unknown_part", "no_part", "ambiguous_scope"};

struct ParseResult {
  std::string positive_instruction;  // the rewrite, every avoidance clause stripped.
  std::vector<PartFlag> parts;       // complete vocabulary (a set: no name twice).
  std::string forbidden_part;        // first forbidden part, "" when none.
  std::string prompt_a;              // == positive_instruction.
  std::string prompt_b;              // "Grasp the {category} by the {part}", "" when none.
  std::string backend;               // "rules" or "llm".
  int attempts = 0;                  // LLM requests made (0 for rules and for cache hits).
  bool fell_back = false;            // the LLM was wanted but the rules answered.
  std::string fallback_reason;       // e.g. "llm: circuit open".
  bool cache_hit = false;            // served from the LLM reply cache.
  // Negations not tied to a vocabulary part, in the order written (empty when all resolved).
  std::vector<UnresolvedNegation> unresolved;

  // Names of the forbidden parts, in vocabulary order.
  std::vector<std::string> ForbiddenParts() const {
    std::vector<std::string> out;
    for (const PartFlag& p : parts) {
      if (p.forbidden) out.push_back(p.name);
    }
    return out;
  }
};

}  // namespace negrasp::parser
