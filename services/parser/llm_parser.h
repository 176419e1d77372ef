#pragma once
// LlmParser: the paper's LLM instruction parser (Sec. 3.2, Appendix "LLM Instruction Parser")
// against any OpenAI-compatible endpoint. Per request it sends the paper's system prompt, the
// appendix's few-shot example and the user template, decoded under the reply schema; validates
// the reply locally (ValidateReply); on a rejected reply it reissues the query with the error
// appended, up to `max_attempts` attempts at decreasing temperature (t0, ..., 0, evenly spaced).
// Transport failures (timeout, HTTP error, connection refused) end the attempt at once, since a
// retry would only wait again; the caller falls back to the rules. A circuit breaker skips the
// endpoint after repeated failures, and successful parses are cached by (category, instruction).
//
//   ASSIGN_OR_RETURN(auto llm, LlmParser::Create(options, &rules, &metrics));
//   LlmOutcome out = llm->Parse("mug", "Grasp the mug by the body, never the handle.", deadline);
//   if (!out.result.ok()) { /* fall back; out.attempts requests were made */ }
//
// Thread-safe.

#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "services/parser/chat_client.h"
#include "services/parser/circuit_breaker.h"
#include "services/parser/lru_cache.h"
#include "services/parser/parse_result.h"
#include "services/parser/parser_metrics.h"
#include "services/parser/rule_parser.h"

namespace negrasp::parser {

struct LlmParserOptions {
  ChatClientOptions client;
  int max_attempts = 3;              // the paper: "up to three attempts".
  double initial_temperature = 0.6;  // first attempt; the last is 0.
  bool few_shot = true;              // send the appendix's teapot example as a turn pair.
  int breaker_failure_threshold = 3;
  absl::Duration breaker_cool_down = absl::Seconds(30);
  std::function<absl::Time()> clock;  // empty = absl::Now (for the breaker).
  size_t cache_capacity = 1024;
};

struct LlmOutcome {
  absl::StatusOr<ParseResult> result = absl::UnknownError("not run");
  int attempts = 0;
  // On failure, the fallback reason label: "circuit_open", "timeout", "transport", "validation".
  std::string failure;
};

class LlmParser {
 public:
  // `rules` (target detection) and `metrics` must outlive the parser; metrics may be null.
  static absl::StatusOr<std::unique_ptr<LlmParser>> Create(LlmParserOptions options,
                                                           const RuleParser* rules,
                                                           ParserMetrics* metrics);
  LlmParser(const LlmParser&) = delete;
  LlmParser& operator=(const LlmParser&) = delete;

  // REQUIRES: inputs passed ValidateParseInput.
  LlmOutcome Parse(std::string_view category, std::string_view instruction,
                   absl::Time deadline = absl::InfiniteFuture());

  // Temperature of attempt `i` (0-based) of `n`.
  static double Temperature(double initial, int i, int n);

  CircuitBreaker::State breaker_state() { return breaker_.state(); }
  const ChatClient& client() const { return *client_; }

 private:
  LlmParser(LlmParserOptions options, std::unique_ptr<ChatClient> client, const RuleParser* rules,
            ParserMetrics* metrics);
  void Publish();
  // True when the cache, the caller's deadline or the open circuit answers `key` without a call
  // to the model; `*out` then holds that answer.
  bool AnswerWithoutModel(const std::string& key, absl::Time deadline, LlmOutcome* out);

  const LlmParserOptions options_;
  std::unique_ptr<ChatClient> client_;
  const RuleParser* rules_;
  ParserMetrics* metrics_;
  CircuitBreaker breaker_;
  LruCache<std::string, ParseResult> cache_;
};

}  // namespace negrasp::parser
