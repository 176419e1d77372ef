#include "clients/bench/load_report.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace negrasp::bench {
namespace {

// Nearest-rank quantile of sorted values; 0 when empty.
double NearestRank(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const size_t rank = static_cast<size_t>(std::ceil(q * sorted.size()));
  return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

double Mean(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

}  // namespace

void LoadReport::Sent(const std::string& id) {
  absl::MutexLock lock(&mu_);
  ++sent_;
  outstanding_.insert(id);
}

void LoadReport::Record(const std::string& id, double latency_s, const std::string& code,
                        const std::string& error,
                        const std::vector<std::pair<std::string, double>>& stages_s) {
  absl::MutexLock lock(&mu_);
  ++received_;
  if (outstanding_.erase(id) == 0 || !seen_.insert(id).second) {
    ++duplicated_;
    return;
  }
  ++codes_[code];
  if (code == "OK") {
    ok_latencies_.push_back(latency_s);
    for (const auto& [stage, seconds] : stages_s) stage_s_[stage].push_back(seconds);
  } else if (!error.empty()) {
    ++errors_[error.substr(0, 120)];
  }
}

int LoadReport::sent() const {
  absl::MutexLock lock(&mu_);
  return sent_;
}
int LoadReport::received() const {
  absl::MutexLock lock(&mu_);
  return received_;
}
int LoadReport::lost() const {
  absl::MutexLock lock(&mu_);
  return static_cast<int>(outstanding_.size());
}
int LoadReport::duplicated() const {
  absl::MutexLock lock(&mu_);
  return duplicated_;
}

double LoadReport::Quantile(double q) const {
  absl::MutexLock lock(&mu_);
  if (ok_latencies_.empty()) return 0;
  std::vector<double> v = ok_latencies_;
  std::sort(v.begin(), v.end());
  return NearestRank(v, q);
}

std::map<std::string, LoadReport::StageSummary> LoadReport::Stages() const {
  std::map<std::string, std::vector<double>> stages;
  {
    absl::MutexLock lock(&mu_);
    stages = stage_s_;
  }
  std::map<std::string, StageSummary> out;
  for (auto& [stage, v] : stages) {
    std::sort(v.begin(), v.end());
    out[stage] = {static_cast<int>(v.size()),
                  Mean(v),
                  NearestRank(v, 0.5),
                  NearestRank(v, 0.9),
                  NearestRank(v, 0.95),
                  NearestRank(v, 0.99),
                  v.back()};
  }
  return out;
}

nlohmann::json LoadReport::Json() const {
  std::vector<double> v;
  nlohmann::json j;
  {
    absl::MutexLock lock(&mu_);
    v = ok_latencies_;
    j = {{"sent", sent_},
         {"received", received_},
         {"ok", ok_latencies_.size()},
         {"lost", outstanding_.size()},
         {"duplicated", duplicated_},
         {"wall_s", wall_s_},
         {"requests_per_s", wall_s_ > 0 ? received_ / wall_s_ : 0.0},
         {"codes", codes_},
         {"errors", errors_}};
  }
  std::sort(v.begin(), v.end());
  j["latency_s"] = {{"mean", Mean(v)},
                    {"min", v.empty() ? 0 : v.front()},
                    {"p50", NearestRank(v, 0.5)},
                    {"p90", NearestRank(v, 0.9)},
                    {"p95", NearestRank(v, 0.95)},
                    {"p99", NearestRank(v, 0.99)},
                    {"max", v.empty() ? 0 : v.back()}};
  j["stages"] = nlohmann::json::object();
  for (const auto& [stage, st] : Stages()) {
    j["stages"][stage] = {{"count", st.count}, {"mean_s", st.mean_s}, {"p50_s", st.p50_s},
                          {"p90_s", st.p90_s}, {"p95_s", st.p95_s},   {"p99_s", st.p99_s},
                          {"max_s", st.max_s}};
  }
  return j;
}

std::string LoadReport::Text(const std::string& title) const {
  std::vector<double> v;
  std::map<std::string, int> codes, errors;
  double wall = 0;
  int sent = 0, received = 0, lost = 0, dup = 0;
  {
    absl::MutexLock lock(&mu_);
    v = ok_latencies_;
    codes = codes_;
    errors = errors_;
    wall = wall_s_;
    sent = sent_;
    received = received_;
    lost = static_cast<int>(outstanding_.size());
    dup = duplicated_;
  }
  std::sort(v.begin(), v.end());
  std::string out = absl::StrCat("\n", title, "\nSummary:\n");
  const double avg = v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  absl::StrAppendFormat(&out, "  Count:        %d\n  Total:        %.2f s\n", sent, wall);
  absl::StrAppendFormat(&out, "  Slowest:      %.2f ms\n  Fastest:      %.2f ms\n",
                        v.empty() ? 0 : 1e3 * v.back(), v.empty() ? 0 : 1e3 * v.front());
  absl::StrAppendFormat(&out, "  Average:      %.2f ms\n  Requests/sec: %.2f\n", 1e3 * avg,
                        wall > 0 ? received / wall : 0.0);
  out += "\nLatency distribution (successful requests):\n";
  for (double q : {0.10, 0.25, 0.50, 0.75, 0.90, 0.95, 0.99}) {
    absl::StrAppendFormat(&out, "  %2.0f %% in %.2f ms\n", 100 * q, 1e3 * Quantile(q));
  }
  if (!v.empty()) {
    out += "\nResponse time histogram:\n";
    const int buckets = 10;
    const double lo = v.front(), hi = v.back(), width = std::max((hi - lo) / buckets, 1e-9);
    std::vector<int> counts(buckets + 1, 0);
    for (double x : v) counts[std::min(buckets, static_cast<int>((x - lo) / width))]++;
    const int peak = *std::max_element(counts.begin(), counts.end());
    for (int b = 0; b <= buckets; ++b) {
      const int bar = peak > 0 ? counts[b] * 40 / peak : 0;
      absl::StrAppendFormat(&out, "  %9.2f ms [%d]\t|%s\n", 1e3 * (lo + b * width), counts[b],
                            std::string(bar, '#'));
    }
  }
  out += "\nStatus code distribution:\n";
  for (const auto& [code, n] : codes)
    absl::StrAppendFormat(&out, "  [%s]\t%d responses\n", code, n);
  if (const auto stages = Stages(); !stages.empty()) {
    out +=
        "\nServer stages (successful requests; ms):\n  stage       n     mean    p50    p90    "
        "p99    max\n";
    for (const auto& [stage, st] : stages) {
      absl::StrAppendFormat(&out, "  %-9s %4d %7.1f %6.1f %6.1f %6.1f %6.1f\n", stage, st.count,
                            1e3 * st.mean_s, 1e3 * st.p50_s, 1e3 * st.p90_s, 1e3 * st.p99_s,
                            1e3 * st.max_s);
    }
  }
  if (!errors.empty()) {
    out += "\nError distribution:\n";
    for (const auto& [e, n] : errors) absl::StrAppendFormat(&out, "  [%d]\t%s\n", n, e);
  }
  absl::StrAppendFormat(
      &out, "\nAccounting: %d sent, %d responses, %d lost, %d duplicated: %s\n", sent, received,
      lost, dup, lost == 0 && dup == 0 ? "every request got exactly one response" : "MISMATCH");
  return out;
}

std::string LoadReport::CsvHeader() {
  return "concurrency,count,ok,errors,lost,duplicated,total_s,rps,avg_ms,p50_ms,p90_ms,p95_ms,"
         "p99_ms,fastest_ms,slowest_ms";
}

std::string LoadReport::CsvRow(int concurrency) const {
  std::vector<double> v;
  int sent, received, lost, dup, ok;
  double wall;
  {
    absl::MutexLock lock(&mu_);
    v = ok_latencies_;
    sent = sent_;
    received = received_;
    lost = static_cast<int>(outstanding_.size());
    dup = duplicated_;
    ok = static_cast<int>(ok_latencies_.size());
    wall = wall_s_;
  }
  std::sort(v.begin(), v.end());
  const double avg = v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  return absl::StrFormat("%d,%d,%d,%d,%d,%d,%.3f,%.3f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f",
                         concurrency, sent, ok, received - ok - dup, lost, dup, wall,
                         wall > 0 ? received / wall : 0.0, 1e3 * avg, 1e3 * Quantile(0.5),
                         1e3 * Quantile(0.9), 1e3 * Quantile(0.95), 1e3 * Quantile(0.99),
                         v.empty() ? 0 : 1e3 * v.front(), v.empty() ? 0 : 1e3 * v.back());
}

}  // namespace negrasp::bench
