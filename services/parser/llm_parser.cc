#include "services/parser/llm_parser.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "common/ontology/ontology.h"
#include "services/parser/prompts.h"
#include "services/parser/reply_validator.h"

namespace negrasp::parser {
namespace {

// What the engine's fallback keeps between attempts: the rules would answer in microseconds, so
// only a small reserve of the caller's deadline is held back for them.
constexpr absl::Duration kFallbackReserve = absl::Milliseconds(20);

CircuitBreaker::Options BreakerOptions(const LlmParserOptions& o) {
  CircuitBreaker::Options b;
  b.failure_threshold = o.breaker_failure_threshold;
  b.cool_down = o.breaker_cool_down;
  b.now = o.clock;
  return b;
}

// The first request for one instruction: the prompts (Appendix "LLM Instruction Parser"), the
// optional worked example, and the reply schema over the category's vocabulary.
ChatRequest FirstRequest(const ReplyContext& ctx, std::string_view instruction, bool few_shot) {
  ChatRequest request;
  request.schema = ReplySchema(ctx.vocabulary);
  request.schema_name = kSchemaName;
  request.messages.push_back({"system", SystemPrompt()});
  request.messages.push_back({"system", UnresolvedPrompt()});
  if (few_shot) {
    request.messages.push_back({"user", FewShotUser()});
    request.messages.push_back({"assistant", FewShotAssistant()});
  }
  request.messages.push_back({"user", UserMessage(ctx.category, instruction)});
  return request;
}

// A validated reply as the parser's result. `spec` is the category's ontology entry, null for an
// unknown `category`.
ParseResult ToParseResult(const ValidatedReply& reply, const ontology::CategorySpec* spec,
                          std::string_view category, int attempts) {
  ParseResult r;
  r.backend = "llm";
  r.attempts = attempts;
  r.positive_instruction = reply.positive_instruction;
  r.unresolved = reply.unresolved;
  // The first flagged part in the model's order is the one used (the paper).
  for (const PartFlag& p : reply.parts) {
    if (p.forbidden) {
      r.forbidden_part = p.name;
      break;
    }
  }
  if (spec != nullptr) {
    // The output is always the ontology's complete vocabulary, in its order.
    for (const auto& part : spec->parts) {
      bool forbidden = false;
      for (const PartFlag& p : reply.parts) {
        if (p.name == part.name) forbidden = p.forbidden;
      }
      r.parts.push_back({part.name, forbidden});
    }
    if (!r.forbidden_part.empty()) {
      r.prompt_b =
          ontology::PromptB(*spec, spec->parts[ontology::PartIndex(*spec, r.forbidden_part)]);
    }
  } else {
    r.parts = reply.parts;
    if (!r.forbidden_part.empty()) r.prompt_b = ontology::PromptB(category, r.forbidden_part);
  }
  r.prompt_a = r.positive_instruction;
  return r;
}

}  // namespace

double LlmParser::Temperature(double initial, int i, int n) {
  if (n <= 1) return initial;
  return initial * static_cast<double>(n - 1 - i) / static_cast<double>(n - 1);
}

absl::StatusOr<std::unique_ptr<LlmParser>> LlmParser::Create(LlmParserOptions options,
                                                             const RuleParser* rules,
                                                             ParserMetrics* metrics) {
  if (options.max_attempts < 1) {
    return absl::InvalidArgumentError("llm_max_attempts: must be at least 1");
  }
  if (options.initial_temperature < 0) {
    return absl::InvalidArgumentError("llm_temperature: must not be negative");
  }
  auto client = ChatClient::Create(options.client);
  if (!client.ok()) return client.status();
  return std::unique_ptr<LlmParser>(
      new LlmParser(std::move(options), *std::move(client), rules, metrics));
}

LlmParser::LlmParser(LlmParserOptions options, std::unique_ptr<ChatClient> client,
                     const RuleParser* rules, ParserMetrics* metrics)
    : options_(std::move(options)),
      client_(std::move(client)),
      rules_(rules),
      metrics_(metrics),
      breaker_(BreakerOptions(options_)),
      cache_(options_.cache_capacity) {}

void LlmParser::Publish() {
  if (metrics_ != nullptr) metrics_->SetCircuitState(static_cast<int>(breaker_.state()));
}

bool LlmParser::AnswerWithoutModel(const std::string& key, absl::Time deadline, LlmOutcome* out) {
  if (std::optional<ParseResult> hit = cache_.Get(key)) {
    if (metrics_ != nullptr) metrics_->CountCacheHit();
    hit->cache_hit = true;
    hit->attempts = 0;
    out->result = *std::move(hit);
    return true;
  }
  // A caller with no time left gets the rules at once; that is not the endpoint's failure.
  if (deadline != absl::InfiniteFuture() && deadline - absl::Now() <= kFallbackReserve) {
    out->failure = "timeout";
    out->result = absl::DeadlineExceededError("llm: no time left before the caller's deadline");
    return true;
  }
  if (!breaker_.Allow()) {
    out->failure = "circuit_open";
    out->result = absl::UnavailableError("llm: circuit open");
    Publish();
    return true;
  }
  return false;
}

LlmOutcome LlmParser::Parse(std::string_view category, std::string_view instruction,
                            absl::Time deadline) {
  LlmOutcome out;
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  // The model sees the ontology's category id ("frying_pan"), as in the paper's prompt.
  const std::string category_id = spec ? spec->name : ontology::NormalizeName(category);
  const std::string key = category_id + '\x1f' + std::string(instruction);
  if (AnswerWithoutModel(key, deadline, &out)) return out;

  ReplyContext ctx;
  ctx.category = category_id;
  ctx.instruction = std::string(instruction);
  ctx.rules = rules_;
  if (spec != nullptr) {
    for (const auto& p : spec->parts) ctx.vocabulary.push_back(p.name);
  }
  ChatRequest request = FirstRequest(ctx, instruction, options_.few_shot);

  absl::Status last = absl::UnknownError("llm: no attempt made");
  for (int i = 0; i < options_.max_attempts; ++i) {
    request.temperature = Temperature(options_.initial_temperature, i, options_.max_attempts);
    request.timeout = deadline == absl::InfiniteFuture()
                          ? absl::InfiniteDuration()
                          : deadline - absl::Now() - kFallbackReserve;
    ++out.attempts;
    if (metrics_ != nullptr) metrics_->CountAttempt();
    const absl::Time start = absl::Now();
    absl::StatusOr<std::string> content = client_->Complete(request);
    if (metrics_ != nullptr)
      metrics_->ObserveLlmLatency(absl::ToDoubleSeconds(absl::Now() - start));
    if (!content.ok()) {
      breaker_.RecordFailure();
      out.failure = absl::IsDeadlineExceeded(content.status()) ? "timeout" : "transport";
      out.result = content.status();
      Publish();
      return out;
    }
    std::string reason;
    absl::StatusOr<ValidatedReply> reply = ValidateReply(*content, ctx, &reason);
    if (!reply.ok()) {
      if (metrics_ != nullptr) metrics_->CountValidationFailure(reason);
      last = reply.status();
      // Reissue with the error appended (Appendix "LLM Instruction Parser").
      request.messages.push_back({"assistant", *content});
      request.messages.push_back(
          {"user", absl::StrCat("Your reply was rejected: ", reply.status().message(),
                                ". Reply again with only the corrected JSON object.")});
      continue;
    }
    ParseResult r = ToParseResult(*reply, spec, category, out.attempts);
    breaker_.RecordSuccess();
    cache_.Put(key, r);
    out.result = std::move(r);
    Publish();
    return out;
  }
  breaker_.RecordFailure();
  out.failure = "validation";
  out.result = absl::FailedPreconditionError(
      absl::StrCat("llm: no valid reply in ", out.attempts, " attempts; last: ", last.message()));
  Publish();
  return out;
}

}  // namespace negrasp::parser
