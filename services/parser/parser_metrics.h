#pragma once
// ParserMetrics: the parser's Prometheus series, registered on the host's registry
// (`host.metrics()`), names `negrasp_parser_*` in base units (docs/reference.md,
// Serving):
//
//   negrasp_parser_requests_total{backend="rules"|"llm"}        parses answered, by backend
//   negrasp_parser_llm_attempts_total                           chat-completion requests sent
//   negrasp_parser_validation_failures_total{reason=...}        rejected replies, by reason
//   negrasp_parser_fallbacks_total{reason=...}                  LLM wanted, rules answered
//   negrasp_parser_cache_hits_total                             parses served from the cache
//   negrasp_parser_llm_request_duration_seconds                 histogram per request
//   negrasp_parser_circuit_state                                0 closed, 1 open, 2 half-open
//
// Thread-safe (prometheus-cpp metrics are).

#include <memory>
#include <string>

namespace prometheus {
class Registry;
template <typename T>
class Family;
class Counter;
class Gauge;
class Histogram;
}  // namespace prometheus

namespace negrasp::parser {

class ParserMetrics {
 public:
  // `registry` may be null: the metrics then live in a private registry.
  explicit ParserMetrics(prometheus::Registry* registry);
  ~ParserMetrics();
  ParserMetrics(const ParserMetrics&) = delete;
  ParserMetrics& operator=(const ParserMetrics&) = delete;

  void CountRequest(const std::string& backend);
  void CountAttempt();
  void CountValidationFailure(const std::string& reason);
  void CountFallback(const std::string& reason);
  void CountCacheHit();
  void ObserveLlmLatency(double seconds);
  void SetCircuitState(int state);

  // Current values, for tests and logs.
  double requests(const std::string& backend) const;
  double attempts() const;
  double validation_failures(const std::string& reason) const;
  double fallbacks(const std::string& reason) const;
  double cache_hits() const;
  double llm_latency_count() const;

 private:
  std::shared_ptr<prometheus::Registry> own_;
  prometheus::Family<prometheus::Counter>* requests_;
  prometheus::Counter* attempts_;
  prometheus::Family<prometheus::Counter>* validation_failures_;
  prometheus::Family<prometheus::Counter>* fallbacks_;
  prometheus::Counter* cache_hits_;
  prometheus::Histogram* latency_;
  prometheus::Gauge* circuit_;
};

}  // namespace negrasp::parser
