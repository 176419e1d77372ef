#pragma once
// Test-time refinement of sampled grasps: a few dozen gradient steps through the forward
// kinematics of the ShadowHand (common/hand) that take a grasp out of the object, keep its
// contacts on the surface, and keep the joints in their limits and the fingers out of each
// other, with the forbidden region F as a hard constraint. Every serious dexterous-grasp
// generator resolves penetration after sampling (DexGraspNet optimises the energy below from
// scratch; here it starts from the generator's grasp, so a few dozen steps suffice).
//
// Energy of one candidate (distances in metres, constants in refine_config.h, sources in
// docs/reference.md, "DexGraspNet's grasp energy"):
//   E =  w_pen   [ Σ_p relu(c − sd_hand(p)) + Σ_h relu(c − s_O(h)) ]
//      + w_dis   Σ_{touching links l} relu(d_l − a)
//      + w_spen  Σ_{keypoint pairs i, j on different fingers} relu(r_i + r_j − ‖k_i − k_j‖)
//      + w_joint E_joints
//      + w_F     Σ_h relu(m − d_F(h))
// where p runs over object points and h over hand surface points, and
//   sd_hand(p)  exact signed distance of an object point to the hand's collision shapes
//               (DexGraspNet's E_pen: object samples inside the hand);
//   s_O(h)      signed distance of a hand point to the object, (h − p*)·n* with p* the nearest
//               object point and n* its outward normal (hand points inside the object); with
//               no normals the unsigned ‖h − p*‖, and the first sum alone sees penetration;
//   d_l         min of s_O over link l's surface points (DexGraspNet's E_dis). The touching
//               links are those an occupied contact slot names and those within the physics
//               squeeze reach of the object at the unrefined pose: the contacts the grasp
//               makes are kept while its overlap is resolved;
//   k_i, r_i    the ends and middle of each finger capsule and its radius (DexGraspNet's
//               E_spen over keypoints, with the capsule radii as the distance);
//   E_joints    the joint-limit violation; d_F(h) the distance of h to the nearest point of F;
//   m the selection margin, c = kClearanceTarget_m (kSynthesisClearance_m in AnnealGrasp),
//   a = kContactTarget_m.
//
// The pose (translation, axis-angle, joints) is stepped with Adam, per-block step sizes in
// refine_config.h. The gradient is exact: each term's dE/dx at points on the links is summed
// into per-link forces and moments and mapped to the pose by
// ShadowHandModel::PoseGradientFromLinkWrenchesEigen, which equals libtorch autograd through the
// torch FK (tested there). Autograd itself was measured first: 214 ms per request at k = 4
// (libtorch's per-op overhead on ~300 small ops a step), 1.5x the p50 of a whole `full` request,
// against a few milliseconds per candidate here.
//
// F is a hard constraint. With clearance(x) = min_h d_F(h) (the unsigned distance of the hand's
// surface points to F; the final selection's signed clearance equals it outside F) and
// C(x) = min(clearance(x), m), an iterate is admissible when C(x) >= C(x_0): refinement never
// brings a grasp closer to F than it was, counting every distance beyond the margin as the margin
// itself. The result is the admissible iterate of lowest energy (x_0 itself when no step helps),
// and it is rejected in favour of x_0 when its measured penetration is higher (the energy sums,
// the measure takes the maximum).
//
//   refine::RefineScene scene{&object_tree, &object_normals, &forbidden_tree, margin_m};
//   ASSIGN_OR_RETURN(std::vector<refine::RefinedGrasp> out,
//                    refine::RefineGrasps(scene, poses, named_links, config));
//   pose = out[0].pose;  // refined when out[0].accepted, else the input
//
// Not a physics check: the sampler sees points, not the mesh, so penetration here is the point
// estimate (GraspMeasures) and the physics service has the last word (FCL against the mesh).
//
// Thread safety: stateless; concurrent calls are safe. Runs on the calling thread, no libtorch.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/geometry/point_kdtree.h"
#include "common/hand/shadow_hand.h"
#include "common/refine/refine_config.h"

namespace negrasp::refine {

using Pose = std::array<double, hand::kPoseDim>;

// What a refinement sees of the request. Pointers are borrowed and must outlive the call.
struct RefineScene {
  const geometry::PointKdTree* object = nullptr;  // the object's surface points; non-empty
  // Outward unit normals, one per object point in the tree's order, or null / empty for none.
  const std::vector<Eigen::Vector3f>* object_normals = nullptr;
  const geometry::PointKdTree* forbidden = nullptr;  // F; may be null or empty (no constraint)
  float margin_m = 0.f;                              // the final selection's margin m
};

// One grasp measured on the point cloud (the plain Eigen path).
struct GraspMeasures {
  // Estimated depth of the hand in the object (m), >= 0: the larger of the deepest object point
  // inside a hand shape and the deepest hand surface point behind the object's surface (the
  // latter only with normals).
  float max_penetration_m = 0.f;
  // Final-selection clearance: min over hand surface points of the distance to F (m); +inf when
  // F is empty.
  float forbidden_clearance_m = 0.f;
  // Links whose collision shapes lie within the metrics' contact threshold τ_v of the object.
  int contact_links = 0;
};
GraspMeasures MeasureGrasp(const RefineScene& scene, const Pose& pose);

// Final-selection clearance alone (GraspMeasures::forbidden_clearance_m): +inf for an empty F.
float ForbiddenClearance(const geometry::PointKdTree& forbidden, const double* pose28);

struct RefinedGrasp {
  Pose pose{};                  // the refined pose when accepted, else the input pose
  bool accepted = false;        // false: refinement did not help and `pose` is the input
  std::string rejected_reason;  // why not accepted ("" when accepted)
  GraspMeasures before;
  GraspMeasures after;  // of `pose`
  int steps_run = 0;
  double energy_before = 0.0;
  double energy_after = 0.0;  // of the returned pose (energy_before when rejected)
};

// ---- Energy-based grasp synthesis (DexGraspNet, docs/reference.md) ----
// The same energy plus E_fc = ‖Σ n_l‖² + ‖Σ (x_l − o) × n_l‖² over kSynthesisContacts contact
// links (x_l the link's point nearest the object surface, n_l the outward normal there, o the
// object's centroid), run from an approach pose by annealed RMSProp steps with Metropolis
// acceptance at a decaying temperature, contact links switched at random (refine_config.h).

// Unweighted terms of the energy at one pose: sums of distances (m), joints in rad, E_fc in
// unit-force and metre-moment squares.
struct EnergyTerms {
  double force_closure = 0.0;     // E_fc (0 unless synthesis)
  double distance = 0.0;          // E_dis: Σ relu(d_l − a) over the contact links
  double penetration = 0.0;       // E_pen: both sums of refine.h
  double self_penetration = 0.0;  // E_spen
  double joints = 0.0;            // E_joints
  double forbidden = 0.0;         // the F barrier's sum
};

struct AnnealedGrasp {
  Pose pose{};  // the lowest-energy admissible iterate, joints clamped
  double energy_start = 0.0, energy_end = 0.0;
  EnergyTerms start, end;
  std::vector<int> contact_links;  // the contact links of `pose`
  int accepted_steps = 0;          // Metropolis acceptances
  GraspMeasures measures;          // of `pose`
  // DexGraspNet's acceptance: E_fc < kAcceptForceClosure, E_dis < kAcceptDistance_m, and (our
  // E_pen carries the clearance offset, so its threshold is on the measure) an estimated
  // penetration under the physics protocol's gate.
  bool passes_thresholds = false;
};

// Anneals one grasp from `start` with `contact_links` (1 to kSynthesisContacts distinct links) as
// the initial contacts. Deterministic for (scene, start, contact_links, config). F, when given,
// is a hard constraint as in RefineGrasps. InvalidArgument as RefineGrasps, and for a bad contact
// list or config.
absl::StatusOr<AnnealedGrasp> AnnealGrasp(const RefineScene& scene, const Pose& start,
                                          const std::vector<int>& contact_links,
                                          const AnnealConfig& config);

// Refines each pose (joints are clamped to their limits first; a refined pose is clamped too).
// named_links[k]: the link indices (in [0, 17)) that candidate k's occupied contact slots name;
// empty for none. Candidates are independent (each result is what it would be alone).
// InvalidArgument for: no candidates, more than kMaxTopK, a size mismatch, a non-finite pose, an
// empty object, normals of the wrong count or not unit length, a link out of range, a bad margin
// or a bad config.
absl::StatusOr<std::vector<RefinedGrasp>> RefineGrasps(
    const RefineScene& scene, const std::vector<Pose>& poses,
    const std::vector<std::vector<int>>& named_links, const RefineConfig& config);

}  // namespace negrasp::refine
