#pragma once
// LoadReport: what a load run measured, printed the way ghz and perf_analyzer print it: count,
// total, requests/s, fastest/slowest/average, p50/p90/p95/p99 over successful requests, a latency
// histogram, status-code and error distributions; and one CSV row per concurrency level.
//
// Accounting: every request sent is recorded by id; Record() of an id never sent, or twice, is a
// duplicate, and ids never recorded are lost. `Complete()` is true when nothing was lost or
// duplicated.

#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace negrasp::bench {

class LoadReport {
 public:
  void Sent(const std::string& id);
  // Latency in seconds and the gRPC status code name ("OK", "RESOURCE_EXHAUSTED", ...).
  void Record(const std::string& id, double latency_s, const std::string& code,
              const std::string& error);
  void SetWallTime(double seconds) { wall_s_ = seconds; }

  int sent() const;
  int received() const;
  int lost() const;
  int duplicated() const;
  bool Complete() const { return lost() == 0 && duplicated() == 0; }

  // Quantile q in [0, 1] over successful latencies (seconds); 0 when none.
  double Quantile(double q) const;
  std::string Text(const std::string& title) const;
  static std::string CsvHeader();
  std::string CsvRow(int concurrency) const;
  const std::map<std::string, int>& codes() const { return codes_; }

 private:
  mutable std::mutex mu_;
  std::set<std::string> outstanding_;
  std::set<std::string> seen_;
  int sent_ = 0, received_ = 0, duplicated_ = 0;
  std::vector<double> ok_latencies_;
  std::map<std::string, int> codes_;
  std::map<std::string, int> errors_;
  double wall_s_ = 0;
};

}  // namespace negrasp::bench
