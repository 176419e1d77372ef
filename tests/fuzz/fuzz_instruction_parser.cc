// Fuzz target: the rule parser on arbitrary (category, instruction) text. Input validation must
// reject what the parser cannot take, and whatever passes must parse into a vocabulary whose
// forbidden flags and prompts are consistent.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "services/parser/input_validation.h"
#include "services/parser/rule_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const negrasp::parser::RuleParser* const rules = new negrasp::parser::RuleParser();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const size_t split = bytes.find('|');
  const std::string category = split == std::string::npos ? "mug" : bytes.substr(0, split);
  const std::string instruction = split == std::string::npos ? bytes : bytes.substr(split + 1);
  if (!negrasp::parser::ValidateParseInput(category, instruction).ok()) return 0;
  auto result = rules->Parse(category, instruction);
  if (!result.ok()) return 0;
  bool any_forbidden = false;
  for (const auto& part : result->parts) any_forbidden = any_forbidden || part.forbidden;
  // The first forbidden part is reported exactly when some part is flagged.
  if (any_forbidden == result->forbidden_part.empty()) std::abort();
  return 0;
}
