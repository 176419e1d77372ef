#include "common/steering/final_selection.h"

#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/scores/scores.h"

namespace negrasp::steering {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

float OrInf(float v) { return std::isnan(v) ? kInf : v; }

// True when candidate a beats b at a rung at or above τ_v: executable first, then (both
// executable, both measured) more links in contact, then closer to the object, then larger
// clearance, then (implicitly, by scan order) lower index.
bool CloserToObject(const ParticleGeometry& a, const ParticleGeometry& b) {
  if (a.executable != b.executable) return a.executable;
  if (a.executable && a.contact_links >= 0 && b.contact_links >= 0 &&
      a.contact_links != b.contact_links) {
    return a.contact_links > b.contact_links;
  }
  const float da = OrInf(a.object_distance_m);
  const float db = OrInf(b.object_distance_m);
  if (da != db) return da < db;
  return a.clearance_m > b.clearance_m;
}

// True when a beats b below τ_v: larger clearance, then executable, then closer to the object.
// REQUIRES: neither clearance is NaN.
bool ClearerOfF(const ParticleGeometry& a, const ParticleGeometry& b) {
  if (a.clearance_m != b.clearance_m) return a.clearance_m > b.clearance_m;
  if (a.executable != b.executable) return a.executable;
  return OrInf(a.object_distance_m) < OrInf(b.object_distance_m);
}

// The rungs m, m/2, ..., m/2^K with τ_v inserted between them when m > τ_v, then 0
// (Sec. 3.4: "a progressively relaxed margin"), strictly decreasing.
std::vector<float> MarginLadder(float margin_m, int relaxations) {
  const float threshold_m = scores::kContactThresholdM;
  std::vector<float> ladder;
  auto push = [&ladder](float rung) {
    if (ladder.empty() || rung < ladder.back()) ladder.push_back(rung);
  };
  for (int j = 0; j <= relaxations; ++j) {
    const float rung = std::ldexp(margin_m, -j);
    if (j > 0 && rung < threshold_m && ladder.back() > threshold_m) push(threshold_m);
    push(rung);
  }
  if (ladder.back() > threshold_m) push(threshold_m);
  push(0.f);
  return ladder;
}

}  // namespace

std::string_view SelectionRuleName(SelectionRule rule) {
  switch (rule) {
    case SelectionRule::kMargin:
      return "margin";
    case SelectionRule::kRelaxedMargin:
      return "relaxed";
    case SelectionRule::kRelaxedClearance:
      return "relaxed_clearance";
    case SelectionRule::kLeastViolating:
      return "least_violating";
  }
  return "unknown";
}

absl::StatusOr<Selection> SelectBest(const std::vector<ParticleGeometry>& geometry, float margin_m,
                                     int relaxations) {
  if (geometry.empty()) {
    return absl::InvalidArgumentError("SelectBest: no candidates");
  }
  if (!std::isfinite(margin_m) || margin_m < 0.f) {
    return absl::InvalidArgumentError(
        absl::StrCat("SelectBest: margin_m must be finite and >= 0, got ", margin_m));
  }
  if (relaxations < 0 || relaxations > 16) {
    return absl::InvalidArgumentError(
        absl::StrCat("SelectBest: relaxations must be in [0, 16], got ", relaxations));
  }
  const std::vector<float> ladder = MarginLadder(margin_m, relaxations);
  const int n = static_cast<int>(geometry.size());
  for (size_t level = 0; level < ladder.size(); ++level) {
    const float rung = ladder[level];
    // The first rung is the caller's margin as given; a relaxed rung under τ_v admits only
    // candidates that violate the metric, so it takes the one farthest from F.
    const bool by_clearance = level > 0 && rung < scores::kContactThresholdM;
    int best = -1;
    int qualified = 0;
    for (int k = 0; k < n; ++k) {
      // NaN >= rung is false: an unmeasured candidate never qualifies.
      if (!(geometry[k].clearance_m >= rung)) continue;
      ++qualified;
      if (best < 0 || (by_clearance ? ClearerOfF(geometry[k], geometry[best])
                                    : CloserToObject(geometry[k], geometry[best]))) {
        best = k;
      }
    }
    if (best >= 0) {
      Selection s;
      s.index = best;
      s.rule = level == 0     ? SelectionRule::kMargin
               : by_clearance ? SelectionRule::kRelaxedClearance
                              : SelectionRule::kRelaxedMargin;
      s.margin_used_m = rung;
      s.num_qualified = qualified;
      return s;
    }
  }
  // Every measured candidate penetrates F: the least-violating one (largest signed clearance).
  int best = -1;
  for (int k = 0; k < n; ++k) {
    if (std::isnan(geometry[k].clearance_m)) continue;
    if (best < 0 || ClearerOfF(geometry[k], geometry[best])) best = k;
  }
  Selection s;
  s.index = best < 0 ? 0 : best;  // all NaN: nothing to rank, take the first.
  s.rule = SelectionRule::kLeastViolating;
  s.margin_used_m = std::numeric_limits<float>::quiet_NaN();
  s.num_qualified = 0;
  return s;
}

absl::StatusOr<std::vector<Selection>> RankCandidates(const std::vector<ParticleGeometry>& geometry,
                                                      float margin_m, int relaxations, int k) {
  if (k < 1) {
    return absl::InvalidArgumentError(absl::StrCat("RankCandidates: k must be >= 1, got ", k));
  }
  std::vector<ParticleGeometry> rest = geometry;
  std::vector<int> index(geometry.size());
  for (size_t i = 0; i < index.size(); ++i) index[i] = static_cast<int>(i);
  std::vector<Selection> order;
  while (static_cast<int>(order.size()) < k && !rest.empty()) {
    absl::StatusOr<Selection> pick = SelectBest(rest, margin_m, relaxations);
    if (!pick.ok()) return pick.status();
    const int local = pick->index;
    pick->index = index[local];
    order.push_back(*pick);
    rest.erase(rest.begin() + local);
    index.erase(index.begin() + local);
  }
  return order;
}

}  // namespace negrasp::steering
