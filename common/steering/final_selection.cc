#include "common/steering/final_selection.h"

#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace negrasp::steering {

namespace {

// True when candidate a beats b among already-qualified candidates: executable first, then
// closer to the object, then larger clearance, then (implicitly, by scan order) lower index.
bool CloserToObject(const ParticleGeometry& a, const ParticleGeometry& b) {
  if (a.executable != b.executable) return a.executable;
  const float da = std::isnan(a.object_distance_m) ? std::numeric_limits<float>::infinity()
                                                   : a.object_distance_m;
  const float db = std::isnan(b.object_distance_m) ? std::numeric_limits<float>::infinity()
                                                   : b.object_distance_m;
  if (da != db) return da < db;
  return a.clearance_m > b.clearance_m;
}

}  // namespace

std::string_view SelectionRuleName(SelectionRule rule) {
  switch (rule) {
    case SelectionRule::kMargin:
      return "margin";
    case SelectionRule::kRelaxedMargin:
      return "relaxed";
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
  // The margin ladder m, m/2, ..., m/2^K, 0 (Sec. 3.4: "a progressively relaxed margin").
  std::vector<float> ladder;
  for (int j = 0; j <= relaxations; ++j) ladder.push_back(std::ldexp(margin_m, -j));
  if (ladder.back() != 0.f) ladder.push_back(0.f);

  for (size_t level = 0; level < ladder.size(); ++level) {
    const float margin = ladder[level];
    int best = -1;
    int qualified = 0;
    for (int k = 0; k < static_cast<int>(geometry.size()); ++k) {
      // NaN >= margin is false: an unmeasured candidate never qualifies.
      if (!(geometry[k].clearance_m >= margin)) continue;
      ++qualified;
      if (best < 0 || CloserToObject(geometry[k], geometry[best])) best = k;
    }
    if (best >= 0) {
      Selection s;
      s.index = best;
      s.rule = level == 0 ? SelectionRule::kMargin : SelectionRule::kRelaxedMargin;
      s.margin_used_m = margin;
      s.num_qualified = qualified;
      return s;
    }
  }
  // Nobody is clear of F: the least-violating candidate (largest clearance), ties to the one
  // closer to the object.
  int best = -1;
  for (int k = 0; k < static_cast<int>(geometry.size()); ++k) {
    if (std::isnan(geometry[k].clearance_m)) continue;
    if (best < 0 || geometry[k].clearance_m > geometry[best].clearance_m ||
        (geometry[k].clearance_m == geometry[best].clearance_m &&
         CloserToObject(geometry[k], geometry[best]))) {
      best = k;
    }
  }
  Selection s;
  s.index = best < 0 ? 0 : best;  // all NaN: nothing to rank, take the first.
  s.rule = SelectionRule::kLeastViolating;
  s.margin_used_m = std::numeric_limits<float>::quiet_NaN();
  s.num_qualified = 0;
  return s;
}

absl::StatusOr<std::vector<Selection>> RankCandidates(
    const std::vector<ParticleGeometry>& geometry, float margin_m, int relaxations, int k) {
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
