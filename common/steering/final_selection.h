#pragma once
// Final selection of Algorithm 1 (paper Sec. 3.4 "Final selection"): pick one grasp from the N
// survivors by the exact hand-surface check rather than the contact proxy Φ.
//
// The caller measures every final particle with forward kinematics of the hand (this library
// knows no hand model) and hands over, per particle, the clearance of the hand surface from the
// forbidden region F and the distance of the hand to the object O. SelectBest keeps the
// candidates whose clearance is at least the margin m and returns the one closest to the object;
// when none qualifies it relaxes the margin stepwise (m, m/2, ..., m/2^K, 0) and finally falls
// back to the candidate of largest clearance (the least violating one).
//
//   ASSIGN_OR_RETURN(Selection pick, SelectBest(geometry, /*margin_m=*/0.01f, /*relax=*/3));
//   const HandPose& chosen = poses[pick.index];
//
// Torch-free on purpose: services may run it on poses from anywhere.

#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace negrasp::steering {

// What the caller's forward kinematics reports for one final particle.
struct ParticleGeometry {
  // Minimum distance (m) from the hand surface to F; <= 0 means touching or penetrating F.
  // +inf when F is empty. NaN never qualifies and ranks last.
  float clearance_m = 0.f;
  // Distance (m) from the hand to the object surface; smaller is a firmer grasp. The caller
  // decides the exact measure (e.g. mean fingertip-to-surface distance). NaN ranks last.
  float object_distance_m = 0.f;
  // False when the caller knows the grasp cannot be executed as it stands (after test-time
  // refinement: its estimated penetration exceeds the tolerance). Among candidates admitted at
  // the same margin, executable ones win before distance to the object is compared.
  bool executable = true;
};

enum class SelectionRule {
  kMargin,          // clearance >= m.
  kRelaxedMargin,   // clearance >= a relaxed margin in (0, m) or >= 0.
  kLeastViolating,  // nobody clear of F even at margin 0: the largest clearance.
};
std::string_view SelectionRuleName(SelectionRule rule);  // "margin", "relaxed", "least_violating"

struct Selection {
  int index = -1;
  SelectionRule rule = SelectionRule::kMargin;
  float margin_used_m = 0.f;  // the margin that admitted `index` (NaN for kLeastViolating).
  int num_qualified = 0;      // candidates admitted at margin_used_m.
};

// REQUIRES: geometry non-empty, margin_m finite and >= 0, 0 <= relaxations <= 16.
// Ties on object distance go to the larger clearance, then to the lower index.
absl::StatusOr<Selection> SelectBest(const std::vector<ParticleGeometry>& geometry, float margin_m,
                                     int relaxations);

// The first min(k, size) candidates in the order SelectBest picks them: the best, then the best
// of the rest, and so on (test-time refinement takes the top k of this order). Each Selection is
// SelectBest's among the candidates left at its turn, with `index` into `geometry`; the first is
// SelectBest(geometry) itself. Same REQUIRES as SelectBest, and k >= 1.
absl::StatusOr<std::vector<Selection>> RankCandidates(
    const std::vector<ParticleGeometry>& geometry, float margin_m, int relaxations, int k);

}  // namespace negrasp::steering
