#pragma once
// RuleParser: the embedded instruction parser (the default backend, and the fallback whenever
// the LLM fails or is absent). It does what the paper's LLM parser does (Sec. 3.2, Appendix
// "LLM Instruction Parser") with a vocabulary and a negation grammar instead of a model:
//
//   RuleParser rules;
//   ParseResult r = *rules.Parse("mug", "Grasp the mug by the body but never touch the handle.");
//   r.positive_instruction == "Grasp the mug by the body."
//   r.parts == {{"mug_body", false}, {"mug_handle", true}};  r.forbidden_part == "mug_handle"
//   r.prompt_b == "Grasp the mug by the handle"
//
// Vocabulary: the ontology's parts and synonyms (common/ontology) for known categories; for an
// unknown category the parts named in the text, called `{category_noun}_{part}`, plus
// `{noun}_body` so that grounding always has a part that is not forbidden.
//
// Grammar: a part is forbidden when it falls in the scope of a negation cue. The cues are the
// one shared table (common/text/negation_vocabulary.h), each with its role: forward cues
// (never, don't, under no circumstances, avoid, no contact with, without, except, refrain from)
// scope to the end of their clause; spatial ones (keep off, stay away from, steer clear of) only
// forbid a thing; post-positioned ones ("the spout is off-limits", "the lid must not be
// touched", "the spout should see no contact") scope back to the clause start; labels ("Blade:
// forbidden.", "Head - no.", "Avoid: spout") tie a cue to the label's part; "leave ... alone"
// scopes its gap. Exclusive forms ("only the handle", "the cap and nothing else", "nothing but
// the handle", "every part except the handle is off-limits") forbid every other part of a known
// category. "it" / "them" take the last part named that is not where to grasp; "the X itself"
// is the object's body. Negations of an outcome ("avoid dropping it", "without spilling") and
// negated descriptions ("it's not heavy") flag nothing but are still stripped from the rewrite.
// A part named as where to grasp is never forbidden.
//
// Never silently: a negation the grammar cannot tie to a vocabulary part ("do not press the
// trigger" on a mug, "don't touch it" with no antecedent) is returned in
// ParseResult::unresolved ("unknown_part", "no_part", "ambiguous_scope") and still stripped
// from prompt A; it is never mapped to a neighbouring part.
//
// Thread-safe: Parse is const and keeps no state between calls.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "services/parser/parse_result.h"

namespace negrasp::parser {

class RuleParser {
 public:
  RuleParser();
  ~RuleParser();
  RuleParser(const RuleParser&) = delete;
  RuleParser& operator=(const RuleParser&) = delete;

  // REQUIRES: inputs passed ValidateParseInput. Never fails for valid input; the StatusOr is for
  // symmetry with the LLM backend.
  absl::StatusOr<ParseResult> Parse(std::string_view category, std::string_view instruction) const;

  // Part names `text` directs the hand to ("by the body", "grab the handle"), outside negations.
  // Used to check that a backend never forbids a part it was told to grasp.
  std::vector<std::string> TargetParts(std::string_view category, std::string_view text) const;

  // The vocabulary of a known category (ontology part names, in order); empty when unknown.
  std::vector<std::string> Vocabulary(std::string_view category) const;

  struct Lexicons;  // per-category phrase tables, built once (rule_parser.cc).

 private:
  std::unique_ptr<Lexicons> lexicons_;
};

}  // namespace negrasp::parser
