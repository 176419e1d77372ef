#pragma once
// CircuitBreaker: stops calling a failing LLM endpoint for a while.
//
// Closed: calls pass; `failure_threshold` consecutive failures open it. Open: calls are refused
// (the parser answers from the rules at once) until `cool_down` has passed, then it half-opens.
// Half-open: one probe call passes (the others are still refused); its success closes the
// breaker, its failure opens it again for another cool-down.
//
//   CircuitBreaker breaker({.failure_threshold = 3, .cool_down = absl::Seconds(30)});
//   if (!breaker.Allow()) return Fallback("circuit open");
//   ok ? breaker.RecordSuccess() : breaker.RecordFailure();
//
// Thread-safe.

#include <functional>

#include "absl/base/thread_annotations.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"

namespace negrasp::parser {

class CircuitBreaker {
 public:
  enum class State { kClosed = 0, kOpen = 1, kHalfOpen = 2 };
  struct Options {
    int failure_threshold = 3;
    absl::Duration cool_down = absl::Seconds(30);
    std::function<absl::Time()> now;  // empty = absl::Now (tests pass a fake clock).
  };

  explicit CircuitBreaker(Options options);
  CircuitBreaker(const CircuitBreaker&) = delete;
  CircuitBreaker& operator=(const CircuitBreaker&) = delete;

  // True when a call may go ahead; in half-open, true once per probe.
  bool Allow();
  void RecordSuccess();
  void RecordFailure();
  // The state now (an open breaker past its cool-down reads as half-open).
  State state();

 private:
  absl::Time Now() const { return options_.now ? options_.now() : absl::Now(); }

  const Options options_;
  absl::Mutex mu_;
  State state_ ABSL_GUARDED_BY(mu_) = State::kClosed;
  int failures_ ABSL_GUARDED_BY(mu_) = 0;
  absl::Time opened_at_ ABSL_GUARDED_BY(mu_);
  bool probe_in_flight_ ABSL_GUARDED_BY(mu_) = false;
};

const char* StateName(CircuitBreaker::State state);

}  // namespace negrasp::parser
