#include "services/parser/instruction_parser.h"

#include "services/parser/input_validation.h"

namespace negrasp::parser {

InstructionParser::InstructionParser(ParserOptions options, prometheus::Registry* registry)
    : options_(std::move(options)), metrics_(registry) {}

absl::StatusOr<std::unique_ptr<InstructionParser>> InstructionParser::Create(
    ParserOptions options, prometheus::Registry* registry) {
  if (options.default_backend != "rules" && options.default_backend != "llm") {
    return absl::InvalidArgumentError("default_backend: must be \"rules\" or \"llm\"");
  }
  std::unique_ptr<InstructionParser> parser(new InstructionParser(options, registry));
  if (options.llm.has_value()) {
    auto llm = LlmParser::Create(*options.llm, &parser->rules_, &parser->metrics_);
    if (!llm.ok()) return llm.status();
    parser->llm_ = *std::move(llm);
  }
  return parser;
}

absl::StatusOr<ParseResult> InstructionParser::Parse(std::string_view category,
                                                     std::string_view instruction,
                                                     std::string_view backend,
                                                     absl::Time deadline) {
  absl::Status valid = ValidateParseInput(category, instruction, backend);
  if (!valid.ok()) return valid;
  const std::string want = backend.empty() ? options_.default_backend : std::string(backend);
  std::string fallback_reason;
  int attempts = 0;
  if (want == "llm") {
    if (llm_ == nullptr) {
      fallback_reason = "llm: not configured";
      metrics_.CountFallback("not_configured");
    } else {
      LlmOutcome out = llm_->Parse(category, instruction, deadline);
      if (out.result.ok()) {
        metrics_.CountRequest("llm");
        return *std::move(out.result);
      }
      attempts = out.attempts;
      fallback_reason = std::string(out.result.status().message());
      metrics_.CountFallback(out.failure);
    }
  }
  absl::StatusOr<ParseResult> r = rules_.Parse(category, instruction);
  if (!r.ok()) return r.status();
  r->attempts = attempts;
  r->fell_back = want == "llm";
  r->fallback_reason = fallback_reason;
  metrics_.CountRequest("rules");
  return r;
}

}  // namespace negrasp::parser
