#pragma once
// Final selection of Algorithm 1 (paper Sec. 3.4 "Final selection"): pick one grasp from the N
// survivors by the exact hand-surface check rather than the contact proxy Φ.
//
// The caller measures every final particle with forward kinematics of the hand (this library
// knows no hand model) and hands over, per particle, the SIGNED clearance of the hand from the
// forbidden region F (negative when the hand penetrates F) and the distance of the hand to the
// object O. The paper keeps the candidates at least the margin m from F, returns the one closest
// to the object, and otherwise "falls back to the least-violating candidate under a
// progressively relaxed margin". Here that reads, with τ_v = scores::kContactThresholdM (4 mm,
// the violation threshold of Viol_i = 1[d(H, F) < τ_v]; docs/reference.md, "The paper"):
//
//   rung        admits               picks                                     rule
//   m           clearance >= m       executable first, then most links in      kMargin
//                                    contact, then closest to O
//   m/2^j >= τ_v, and τ_v itself (inserted when m > τ_v)
//               clearance >= rung    the same order                            kRelaxedMargin
//   m/2^j < τ_v, and 0
//               clearance >= rung    the LARGEST clearance                     kRelaxedClearance
//   none        (every clearance < 0: all penetrate F)
//                                    the largest (least negative) clearance    kLeastViolating
//
// Below τ_v every admitted candidate violates the metric, so a rung there must not trade
// clearance for closeness: that is what let a violating particle win over a compliant one. With
// the τ_v rung in the ladder, a compliant candidate (clearance >= τ_v) is always chosen before
// any violating one when m >= τ_v (the default). With m < τ_v the first rung admits violating
// candidates by the caller's explicit choice (the margin sweep). Signed clearances make the last
// branch reachable: a candidate inside F never passes the rung at 0.
//
//   ASSIGN_OR_RETURN(Selection pick, SelectBest(geometry, config.margin_m, /*relax=*/3));
//   const HandPose& chosen = poses[pick.index];
//
// Torch-free on purpose: services may run it on poses from anywhere. Stateless, thread-safe.

#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace negrasp::steering {

// What the caller's forward kinematics reports for one final particle.
struct ParticleGeometry {
  // Signed clearance (m) of the hand from F: the minimum distance from the hand surface to F
  // when the hand and F do not overlap, negative (minus the penetration depth) when they do; 0
  // means touching. +inf when F is empty. NaN never qualifies and ranks last.
  float clearance_m = 0.f;
  // Distance (m) from the hand to the object surface; smaller is a firmer grasp. The caller
  // decides the exact measure (e.g. mean fingertip-to-surface distance). NaN ranks last.
  float object_distance_m = 0.f;
  // False when the caller knows the grasp cannot be executed as it stands (after test-time
  // refinement: its estimated penetration exceeds the tolerance). Among candidates admitted at
  // the same rung at or above τ_v, executable ones win before distance to the object is
  // compared; below τ_v it only breaks ties of clearance.
  bool executable = true;
  // Links within τ_v of the object after test-time refinement, or -1 when not measured (an
  // unrefined particle's count is inflated by its penetration). Between two executable
  // candidates admitted at the same rung at or above τ_v that both have a count, more links in
  // contact win before distance to the object is compared. A refined grasp that touches with more
  // links is held more often: on 400 NegGrasp train-split requests, 0 % of the refined candidates
  // with no link in contact passed physics, 24 % with 5, 56 % with 8 and every one with 12 or
  // more, and picking by it held 190 grasps instead of 168 (docs/results/selection-order/).
  int contact_links = -1;
};

enum class SelectionRule {
  kMargin,            // clearance >= m, closest to the object.
  kRelaxedMargin,     // clearance >= a relaxed rung in [τ_v, m), closest to the object.
  kRelaxedClearance,  // clearance >= a rung below τ_v (0 included): the largest clearance.
  kLeastViolating,    // every candidate penetrates F (or is NaN): the largest clearance.
};
// "margin", "relaxed", "relaxed_clearance", "least_violating".
std::string_view SelectionRuleName(SelectionRule rule);

struct Selection {
  int index = -1;
  SelectionRule rule = SelectionRule::kMargin;
  float margin_used_m = 0.f;  // the rung that admitted `index` (NaN for kLeastViolating).
  int num_qualified = 0;      // candidates admitted at margin_used_m.
};

// REQUIRES: geometry non-empty, margin_m finite and >= 0, 0 <= relaxations <= 16.
// Ties on object distance go to the larger clearance, then to the lower index; ties on
// clearance (below τ_v) to the executable one, then to the closer one, then to the lower index.
absl::StatusOr<Selection> SelectBest(const std::vector<ParticleGeometry>& geometry, float margin_m,
                                     int relaxations);

// The first min(k, size) candidates in the order SelectBest picks them: the best, then the best
// of the rest, and so on (test-time refinement takes the top k of this order). Each Selection is
// SelectBest's among the candidates left at its turn, with `index` into `geometry`; the first is
// SelectBest(geometry) itself, and no violating candidate precedes a compliant one. Same
// REQUIRES as SelectBest, and k >= 1.
absl::StatusOr<std::vector<Selection>> RankCandidates(const std::vector<ParticleGeometry>& geometry,
                                                      float margin_m, int relaxations, int k);

}  // namespace negrasp::steering
