#include "common/scores/scores.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "common/geometry/point_kdtree.h"

namespace negrasp::scores {
namespace {

constexpr int kNumMetrics = static_cast<int>(Metric::kParticleSpread) + 1;

double Median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double hi = v[mid];
  if (v.size() % 2 == 1) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + mid);
  return 0.5 * (lo + hi);
}

// Case indices grouped by cell, in a fixed (sorted) cell order.
std::vector<std::vector<int>> GroupByCell(const std::vector<ScoredCase>& cases) {
  std::map<std::string, std::vector<int>> cells;
  for (int i = 0; i < static_cast<int>(cases.size()); ++i) cells[cases[i].cell].push_back(i);
  std::vector<std::vector<int>> out;
  for (auto& [cell, idx] : cells) out.push_back(std::move(idx));
  return out;
}

// Macro over cells of the given case indices (a bootstrap draw or the full sample).
double MacroOf(const std::vector<ScoredCase>& cases, const std::vector<std::vector<int>>& cells,
               Metric m) {
  double sum = 0;
  int n = 0;
  for (const auto& idx : cells) {
    if (idx.empty()) continue;
    std::vector<double> v;
    v.reserve(idx.size());
    for (int i : idx) v.push_back(Value(cases[i].score, m));
    double inner = 0;
    if (m == Metric::kClear) {
      inner = Median(v);
    } else {
      for (double x : v) inner += x;
      inner /= static_cast<double>(v.size());
    }
    sum += inner;
    ++n;
  }
  return n == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / n;
}

}  // namespace

CaseScore ScoreCase(const std::vector<Eigen::Vector3f>& hand_points,
                    const std::vector<Eigen::Vector3f>& object_points,
                    const std::vector<int>& labels, int forbidden_label,
                    const std::vector<int>& target_labels, int stable, float threshold_m) {
  CaseScore s;
  const geometry::PointKdTree hand(hand_points);
  float clear = std::numeric_limits<float>::infinity();
  float nearest_object = std::numeric_limits<float>::infinity();
  int contacts = 0, forbidden_contacts = 0;
  for (size_t i = 0; i < object_points.size(); ++i) {
    const float d = hand.NearestDistance(object_points[i]);
    const int label = i < labels.size() ? labels[i] : -1;
    nearest_object = std::min(nearest_object, d);
    if (label == forbidden_label) clear = std::min(clear, d);
    if (d < threshold_m) {
      ++contacts;
      if (label == forbidden_label) ++forbidden_contacts;
      if (std::find(target_labels.begin(), target_labels.end(), label) != target_labels.end() &&
          label != forbidden_label) {
        s.hit = true;
      }
    }
  }
  s.clear_m = clear;
  s.viol = clear < threshold_m;
  s.cont = contacts == 0 ? 0.f : static_cast<float>(forbidden_contacts) / contacts;
  s.contact = nearest_object < threshold_m;
  s.csr = !s.viol && s.hit && s.contact;
  s.stable = stable;
  s.tsr = stable == 1 && !s.viol;
  return s;
}

const char* MetricName(Metric m) {
  switch (m) {
    case Metric::kViol:
      return "viol";
    case Metric::kCont:
      return "cont";
    case Metric::kClear:
      return "clear_m";
    case Metric::kCsr:
      return "csr";
    case Metric::kTsr:
      return "tsr";
    case Metric::kHit:
      return "hit";
    case Metric::kContact:
      return "contact";
    case Metric::kStable:
      return "stable";
    case Metric::kPenetration:
      return "penetration_m";
    case Metric::kParticleViol:
      return "particle_viol";
    case Metric::kParticleSpread:
      return "particle_spread_m";
  }
  return "?";
}

double Value(const CaseScore& s, Metric m) {
  switch (m) {
    case Metric::kViol:
      return s.viol;
    case Metric::kCont:
      return s.cont;
    case Metric::kClear:
      return s.clear_m;
    case Metric::kCsr:
      return s.csr;
    case Metric::kTsr:
      return s.tsr;
    case Metric::kHit:
      return s.hit;
    case Metric::kContact:
      return s.contact;
    case Metric::kStable:
      return s.stable == 1;
    case Metric::kPenetration:
      return s.penetration_m;
    case Metric::kParticleViol:
      return s.particle_viol;
    case Metric::kParticleSpread:
      return s.particle_spread_m;
  }
  return 0;
}

double Macro(const std::vector<ScoredCase>& cases, Metric m) {
  return MacroOf(cases, GroupByCell(cases), m);
}

Aggregate AggregateScores(const std::vector<ScoredCase>& cases) {
  Aggregate agg;
  agg.cases = static_cast<int>(cases.size());
  const auto cells = GroupByCell(cases);
  agg.cells = static_cast<int>(cells.size());
  agg.macro.resize(kNumMetrics);
  agg.micro.resize(kNumMetrics);
  for (int k = 0; k < kNumMetrics; ++k) {
    const Metric m = static_cast<Metric>(k);
    agg.macro[k] = MacroOf(cases, cells, m);
    std::vector<double> v;
    for (const auto& c : cases) v.push_back(Value(c.score, m));
    if (m == Metric::kClear) {
      agg.micro[k] = Median(v);
    } else {
      double sum = 0;
      for (double x : v) sum += x;
      agg.micro[k] = v.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / v.size();
    }
  }
  return agg;
}

BootstrapInterval PairedBootstrap(const std::vector<ScoredCase>& a,
                                  const std::vector<ScoredCase>& b, Metric m, int resamples,
                                  uint64_t seed, double confidence) {
  BootstrapInterval out;
  const auto cells = GroupByCell(a);
  out.difference = MacroOf(b, cells, m) - MacroOf(a, cells, m);
  std::mt19937_64 rng(seed);
  std::vector<double> diffs;
  diffs.reserve(resamples);
  std::vector<std::vector<int>> draw(cells.size());
  for (int r = 0; r < resamples; ++r) {
    // Within each cell, draw |S_c| cases with replacement; the same indices score both methods.
    for (size_t c = 0; c < cells.size(); ++c) {
      const auto& idx = cells[c];
      std::uniform_int_distribution<size_t> pick(0, idx.size() - 1);
      draw[c].resize(idx.size());
      for (size_t j = 0; j < idx.size(); ++j) draw[c][j] = idx[pick(rng)];
    }
    diffs.push_back(MacroOf(b, draw, m) - MacroOf(a, draw, m));
  }
  std::sort(diffs.begin(), diffs.end());
  if (!diffs.empty()) {
    const double tail = (1 - confidence) / 2;
    out.low = diffs[static_cast<size_t>(tail * (diffs.size() - 1))];
    out.high = diffs[static_cast<size_t>(std::ceil((1 - tail) * (diffs.size() - 1)))];
  }
  return out;
}

}  // namespace negrasp::scores
