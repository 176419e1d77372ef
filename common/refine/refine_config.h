#pragma once
// The knobs of test-time grasp refinement (refine.h) and their defaults, torch-free so that the
// gateway's request checks and the sampler's proto conversion share one validation.
//
//   refine::RefineConfig config;  // the defaults below
//   config.steps = 200;
//   RETURN_IF_ERROR(refine::ValidateRefineConfig(config));
//
// Every weight and distance of the refinement energy is named here once, with its source
// (DexGraspNet's grasp energy in docs/reference.md, or ours).

#include "absl/status/status.h"
#include "common/physics/protocol.h"

namespace negrasp::refine {

// ---- Energy weights. DexGraspNet: E = E_fc + 100 E_dis + 100 E_pen + 10 E_spen + E_joints. We
// keep its weights for the terms we share; E_fc (force closure) is not used: the contact slots
// already say which links should touch. ----
inline constexpr double kPenetrationWeight = 100.0;     // w_pen, DexGraspNet
inline constexpr double kContactWeight = 100.0;         // w_dis, DexGraspNet
inline constexpr double kSelfPenetrationWeight = 10.0;  // w_spen, DexGraspNet
inline constexpr double kJointLimitWeight = 1.0;        // w_joints, DexGraspNet
// The forbidden-region barrier (ours): a linear hinge ten times steeper than any other term, so
// that no combination of the others can push a hand point into the margin.
inline constexpr double kForbiddenBarrierWeight = 1000.0;

// ---- Distances (ours). ----
// Hand and object are pushed this far apart (m): the physics protocol rejects 1 mm of FCL
// penetration, and the point-cloud estimate of the depth is about a millimetre short on curved
// links (hand surface points lie ~7 mm apart on a fingertip capsule).
inline constexpr double kClearanceTarget_m = 0.001;
// A link that touches (a contact slot names it, or it lies within the squeeze reach of the
// physics protocol at the unrefined pose) is held this close to the surface (m): inside the 4 mm
// reach (common/physics/protocol.h kSqueezeReach_m) by the millimetre the point estimate can be
// off, above the clearance target, so the two terms leave a 2 mm band where neither pulls.
inline constexpr double kContactTarget_m = 0.003;
// The object-inside-hand term looks at the object points within a shape's bounding sphere grown
// by this much (m) at the unrefined pose: a shape moves about a centimetre in one refinement.
inline constexpr float kObjectNeighbourhood_m = 0.01f;

// ---- Adam step sizes per pose block, per step (ours): 0.5 mm, 0.2 degrees, 0.6 degrees. ----
inline constexpr double kTranslationStep_m = 5e-4;
inline constexpr double kRotationStep_rad = 3.5e-3;
inline constexpr double kJointStep_rad = 1e-2;

// ---- Request bounds. ----
inline constexpr int kMaxSteps = 500;
inline constexpr int kMaxTopK = 64;
// 5 cm is beyond anything a hand could execute: a larger tolerance is a unit mistake (mm as m).
inline constexpr float kMaxPenetrationTolerance_m = 0.05f;

struct RefineConfig {
  bool enabled = true;
  // Gradient steps per candidate (see docs/results/neggrasp-small/README.md for the choice).
  int steps = 100;
  // Candidates refined: the first top_k of the final selection's order.
  int top_k = 8;
  // Estimated penetration (m) under which a refined grasp counts as executable; the final
  // selection prefers such candidates among those equally clear of F. The physics protocol's
  // limit.
  float penetration_tolerance_m = static_cast<float>(physics::kPenetrationThreshold_m);
};

// InvalidArgument naming the field (in proto/common.proto's names: refine.steps, ...).
absl::Status ValidateRefineConfig(const RefineConfig& config);

}  // namespace negrasp::refine
