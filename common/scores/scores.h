#pragma once
// The NegGrasp scores of the paper's Metrics appendix, on hand surface points posed by forward
// kinematics, with one contact threshold τ_v = 4 mm for every test:
//   Viol_i = 1[d(H_i, F_i) < τ_v]                                        (Eq. 7)
//   Cont_i = |C_i ∩ F_i| / |C_i|, C_i = {p ∈ O_i : d(H_i, {p}) < τ_v}    (Eq. 8; 0 when C_i = ∅)
//   Clear_i = d(H_i, F_i)                                    (reported as a median)
//   Hit_i = 1[some part of T_i is contacted within τ_v], Contact_i = 1[d(H_i, O_i) < τ_v]
//   CSR_i = (1 − Viol_i) · Hit_i · Contact_i                                (Eq. 9)
//   TSR_i = Stable_i · (1 − Viol_i)
// aggregated macro (mean over (category, forbidden part) cells of the within-cell mean; Clear:
// of the within-cell median; Eq. 10) and micro (over all cases; Eq. 11), and the stratified
// paired bootstrap for differences between methods (resampling within cells, the same indices
// for both methods).
//
//   CaseScore s = ScoreCase(hand_points, object_points, labels, forbidden, targets, stable);
//   Aggregate agg = AggregateScores(rows);          // rows: {cell, score}
//   BootstrapInterval d = PairedBootstrap(rows_a, rows_b, Metric::kViol, 10000, 1);

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "common/scores/contact_threshold.h"

namespace negrasp::scores {

struct CaseScore {
  bool viol = false;
  float cont = 0.f;
  float clear_m = 0.f;  // +inf when F is empty (ungrounded cases are excluded upstream)
  bool hit = false;
  bool contact = false;
  bool csr = false;
  int stable = -1;            // -1 unknown (no physics), 0, 1
  bool tsr = false;           // stable == 1 && !viol
  float penetration_m = 0.f;  // DexGYS extra: deepest object point inside the hand
  // Particle-level measures of the sampler's final population (NaN when the response carried no
  // particles). They see what selection hides: a method can return a compliant grasp from a
  // population that mostly violates. particle_viol: share of the N final particles whose FK
  // clearance from the grounded F is under τ_v. particle_spread_m: the particles' standard
  // deviation of the hand translation, averaged over x, y, z (0 when they collapsed to copies;
  // the paper's "particle dispersion of the grasp parameters", Appendix, churn strength).
  float particle_viol = std::numeric_limits<float>::quiet_NaN();
  float particle_spread_m = std::numeric_limits<float>::quiet_NaN();
};

// hand_points: posed hand surface points H (m). object_points / labels: O with ground-truth part
// labels. forbidden_label: the part index of F. target_labels: T (parts the reference grasp
// touches, minus the forbidden part).
CaseScore ScoreCase(const std::vector<Eigen::Vector3f>& hand_points,
                    const std::vector<Eigen::Vector3f>& object_points,
                    const std::vector<int>& labels, int forbidden_label,
                    const std::vector<int>& target_labels, int stable,
                    float threshold_m = kContactThresholdM);

enum class Metric {
  kViol,
  kCont,
  kClear,
  kCsr,
  kTsr,
  kHit,
  kContact,
  kStable,
  kPenetration,
  kParticleViol,
  kParticleSpread,
};
const char* MetricName(Metric m);
// Per-case value of a metric (booleans as 0/1, Clear in metres).
double Value(const CaseScore& s, Metric m);

struct ScoredCase {
  std::string cell;  // "category/forbidden_part"
  CaseScore score;
};

struct Aggregate {
  int cases = 0;
  int cells = 0;
  // Indexed by Metric.
  std::vector<double> macro;
  std::vector<double> micro;
};
Aggregate AggregateScores(const std::vector<ScoredCase>& cases);
// The macro value of one metric (Eq. 10; Clear uses the within-cell median).
double Macro(const std::vector<ScoredCase>& cases, Metric m);

struct BootstrapInterval {
  double difference = 0;  // macro(b) − macro(a) on the full sample
  double low = 0;         // (1 − confidence) / 2 quantile of the bootstrap differences
  double high = 0;        // (1 + confidence) / 2
  bool excludes_zero() const { return low > 0 || high < 0; }
};
// REQUIRES: a and b score the same cases in the same order (same cells).
BootstrapInterval PairedBootstrap(const std::vector<ScoredCase>& a,
                                  const std::vector<ScoredCase>& b, Metric m, int resamples,
                                  uint64_t seed, double confidence = 0.95);

}  // namespace negrasp::scores
