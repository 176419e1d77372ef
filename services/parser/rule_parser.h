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
// Grammar: a part is forbidden when it falls in the scope of a negation cue (avoid, never, not,
// don't / do not, without, except, other than, rather than, instead of, anything but, refrain
// from, keep (your fingers) off, stay / keep away from, steer clear of, no contact with,
// neither ... nor, leave ... alone, off-limits, untouched, must not be touched, forbidden). A cue
// scopes forward to the end of its clause; the post-positioned ones ("the spout is off-limits",
// "the lid must not be touched") scope back to the clause start. Both clause orders work.
// Negations of an outcome ("avoid dropping it", "without spilling") flag nothing but are still
// stripped from the rewrite. A part named as where to grasp is never forbidden.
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
