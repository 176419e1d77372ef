#include "services/parser/parser_metrics.h"

#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

namespace negrasp::parser {

ParserMetrics::ParserMetrics(prometheus::Registry* registry) {
  if (registry == nullptr) {
    own_ = std::make_shared<prometheus::Registry>();
    registry = own_.get();
  }
  requests_ = &prometheus::BuildCounter()
                   .Name("negrasp_parser_requests_total")
                   .Help("Parses answered, by the backend that answered.")
                   .Register(*registry);
  attempts_ = &prometheus::BuildCounter()
                   .Name("negrasp_parser_llm_attempts_total")
                   .Help("Chat-completion requests sent to the LLM endpoint.")
                   .Register(*registry)
                   .Add({});
  validation_failures_ = &prometheus::BuildCounter()
                              .Name("negrasp_parser_validation_failures_total")
                              .Help("LLM replies rejected by local validation, by reason.")
                              .Register(*registry);
  fallbacks_ = &prometheus::BuildCounter()
                    .Name("negrasp_parser_fallbacks_total")
                    .Help("Parses that wanted the LLM but were answered by the rules, by reason.")
                    .Register(*registry);
  cache_hits_ = &prometheus::BuildCounter()
                     .Name("negrasp_parser_cache_hits_total")
                     .Help("LLM parses served from the (category, instruction) cache.")
                     .Register(*registry)
                     .Add({});
  latency_ = &prometheus::BuildHistogram()
                  .Name("negrasp_parser_llm_request_duration_seconds")
                  .Help("Latency of one chat-completion request, seconds.")
                  .Register(*registry)
                  .Add({}, prometheus::Histogram::BucketBoundaries{0.01, 0.025, 0.05, 0.1, 0.25,
                                                                   0.5, 1, 2.5, 5, 10, 30});
  circuit_ = &prometheus::BuildGauge()
                  .Name("negrasp_parser_circuit_state")
                  .Help("LLM circuit breaker: 0 closed, 1 open, 2 half-open.")
                  .Register(*registry)
                  .Add({});
  // Pre-create the common series so dashboards see zeros.
  requests_->Add({{"backend", "rules"}});
  requests_->Add({{"backend", "llm"}});
}

ParserMetrics::~ParserMetrics() = default;

void ParserMetrics::CountRequest(const std::string& backend) {
  requests_->Add({{"backend", backend}}).Increment();
}
void ParserMetrics::CountAttempt() { attempts_->Increment(); }
void ParserMetrics::CountValidationFailure(const std::string& reason) {
  validation_failures_->Add({{"reason", reason}}).Increment();
}
void ParserMetrics::CountFallback(const std::string& reason) {
  fallbacks_->Add({{"reason", reason}}).Increment();
}
void ParserMetrics::CountCacheHit() { cache_hits_->Increment(); }
void ParserMetrics::ObserveLlmLatency(double seconds) { latency_->Observe(seconds); }
void ParserMetrics::SetCircuitState(int state) { circuit_->Set(state); }

double ParserMetrics::requests(const std::string& backend) const {
  return requests_->Add({{"backend", backend}}).Value();
}
double ParserMetrics::attempts() const { return attempts_->Value(); }
double ParserMetrics::validation_failures(const std::string& reason) const {
  return validation_failures_->Add({{"reason", reason}}).Value();
}
double ParserMetrics::fallbacks(const std::string& reason) const {
  return fallbacks_->Add({{"reason", reason}}).Value();
}
double ParserMetrics::cache_hits() const { return cache_hits_->Value(); }
double ParserMetrics::llm_latency_count() const {
  return static_cast<double>(latency_->Collect().histogram.sample_count);
}

}  // namespace negrasp::parser
