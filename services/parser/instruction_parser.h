#pragma once
// InstructionParser: the parser service's engine. It validates the input, picks the backend
// (the request's preference, else the server default), runs the LLM parser when configured and
// falls back to the rule parser whenever the LLM fails or is absent, so the LLM never makes a
// Parse fail (proto/negrasp/v1/parser.proto: never UNAVAILABLE because of the LLM).
//
//   ParserOptions options;  options.llm = LlmParserOptions{...};  options.default_backend = "llm";
//   ASSIGN_OR_RETURN(auto parser, InstructionParser::Create(options, &host.metrics()));
//   ASSIGN_OR_RETURN(ParseResult r, parser->Parse("mug", "Never touch the handle.", "", deadline));
//
// Thread-safe.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "services/parser/llm_parser.h"
#include "services/parser/parse_result.h"
#include "services/parser/parser_metrics.h"
#include "services/parser/rule_parser.h"

namespace prometheus {
class Registry;
}

namespace negrasp::parser {

struct ParserOptions {
  std::string default_backend = "rules";  // "rules" or "llm".
  std::optional<LlmParserOptions> llm;    // unset: no LLM endpoint configured.
};

class InstructionParser {
 public:
  // `registry` may be null (metrics then go to a private registry).
  static absl::StatusOr<std::unique_ptr<InstructionParser>> Create(ParserOptions options,
                                                                   prometheus::Registry* registry);
  InstructionParser(const InstructionParser&) = delete;
  InstructionParser& operator=(const InstructionParser&) = delete;

  // INVALID_ARGUMENT for bad input (the message names the field); otherwise OK.
  absl::StatusOr<ParseResult> Parse(std::string_view category, std::string_view instruction,
                                    std::string_view backend = "",
                                    absl::Time deadline = absl::InfiniteFuture());

  const RuleParser& rules() const { return rules_; }
  ParserMetrics& metrics() { return metrics_; }
  LlmParser* llm() { return llm_.get(); }

 private:
  InstructionParser(ParserOptions options, prometheus::Registry* registry);

  const ParserOptions options_;
  RuleParser rules_;
  ParserMetrics metrics_;
  std::unique_ptr<LlmParser> llm_;
};

}  // namespace negrasp::parser
