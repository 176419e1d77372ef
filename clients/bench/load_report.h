#pragma once
// LoadReport: what a load run measured, printed the way ghz and perf_analyzer print it: count,
// total, requests/s, fastest/slowest/average, p50/p90/p95/p99 over successful requests, a latency
// histogram, status-code and error distributions; and one CSV row per concurrency level.
//
// Accounting: every request sent is recorded by id; Record() of an id never sent, or twice, is a
// duplicate, and ids never recorded are lost. `Complete()` is true when nothing was lost or
// duplicated.
//
// Stages: a successful response's per-stage server times (GraspResponse.stages: parse, ground,
// sample, validate) are kept per stage name, so the report says where the latency went
// (quantiles per stage, over the successful responses that ran that stage).

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/synchronization/mutex.h"
#include "nlohmann/json.hpp"

namespace negrasp::bench {

class LoadReport {
 public:
  void Sent(const std::string& id);
  // Latency in seconds and the gRPC status code name ("OK", "RESOURCE_EXHAUSTED", ...);
  // `stages_s`: (stage, server seconds) of the response, kept when it counts as successful.
  void Record(const std::string& id, double latency_s, const std::string& code,
              const std::string& error,
              const std::vector<std::pair<std::string, double>>& stages_s = {});
  void SetWallTime(double seconds) {
    absl::MutexLock lock(&mu_);
    wall_s_ = seconds;
  }

  int sent() const;
  int received() const;
  int lost() const;
  int duplicated() const;
  bool Complete() const { return lost() == 0 && duplicated() == 0; }

  // Quantile q in [0, 1] over successful latencies (seconds); 0 when none.
  double Quantile(double q) const;

  struct StageSummary {
    int count = 0;
    double mean_s = 0, p50_s = 0, p90_s = 0, p95_s = 0, p99_s = 0, max_s = 0;
  };
  std::map<std::string, StageSummary> Stages() const;
  // The level's figures: counts, wall time, requests/s, latency quantiles (s) over successful
  // requests, status codes, errors and the stage summaries.
  nlohmann::json Json() const;
  std::string Text(const std::string& title) const;
  static std::string CsvHeader();
  std::string CsvRow(int concurrency) const;
  std::map<std::string, int> codes() const {
    absl::MutexLock lock(&mu_);
    return codes_;
  }

 private:
  mutable absl::Mutex mu_;
  std::set<std::string> outstanding_ ABSL_GUARDED_BY(mu_);
  std::set<std::string> seen_ ABSL_GUARDED_BY(mu_);
  int sent_ ABSL_GUARDED_BY(mu_) = 0;
  int received_ ABSL_GUARDED_BY(mu_) = 0;
  int duplicated_ ABSL_GUARDED_BY(mu_) = 0;
  std::vector<double> ok_latencies_ ABSL_GUARDED_BY(mu_);
  std::map<std::string, std::vector<double>> stage_s_ ABSL_GUARDED_BY(mu_);
  std::map<std::string, int> codes_ ABSL_GUARDED_BY(mu_);
  std::map<std::string, int> errors_ ABSL_GUARDED_BY(mu_);
  double wall_s_ ABSL_GUARDED_BY(mu_) = 0;
};

}  // namespace negrasp::bench
