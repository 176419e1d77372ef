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

#include <cstdint>

#include "absl/status/status.h"
#include "common/physics/protocol.h"

namespace negrasp::refine {

// ---- Energy weights. DexGraspNet: E = E_fc + 100 E_dis + 100 E_pen + 10 E_spen + E_joints. We
// keep its weights. Test-time refinement leaves E_fc (force closure) out: the contact slots
// already say which links should touch; synthesis (AnnealGrasp) uses it. ----
inline constexpr double kForceClosureWeight = 1.0;      // w_fc, DexGraspNet
inline constexpr double kPenetrationWeight = 100.0;     // w_pen, DexGraspNet
inline constexpr double kContactWeight = 100.0;         // w_dis, DexGraspNet
inline constexpr double kSelfPenetrationWeight = 10.0;  // w_spen, DexGraspNet
inline constexpr double kJointLimitWeight = 1.0;        // w_joints, DexGraspNet
// The forbidden-region barrier (ours): a linear hinge ten times steeper than any other term, so
// that no combination of the others can push a hand point into the margin.
inline constexpr double kForbiddenBarrierWeight = 1000.0;

// ---- Distances (ours). ----
// Test-time refinement pushes hand and object this far apart (m): the physics protocol rejects
// 1 mm of FCL penetration, and the point-cloud estimate of the depth falls short of FCL's on
// curved links (hand surface points lie ~7 mm apart on a fingertip capsule). At 1 mm, 38 of 150
// NegGrasp train-split requests (`full`, data/small) failed the gate (18 of them at 1.0-2.5 mm of
// FCL depth); at 2 mm, 30 did, and 65 rather than 62 were stable (docs/results/refine-clearance/).
inline constexpr double kClearanceTarget_m = 0.002;
// Synthesis (AnnealGrasp) keeps 1 mm: the committed grasp records (data/records) were made with
// it, and the ODE filter after it measures FCL depth exactly.
inline constexpr double kSynthesisClearance_m = 0.001;
// A link that touches (a contact slot names it, or it lies within the squeeze reach of the
// physics protocol at the unrefined pose) is held this close to the surface (m): inside the 4 mm
// reach (common/physics/protocol.h kSqueezeReach_m) by the millimetre the point estimate can be
// off, above the clearance targets, so the two terms leave a band where neither pulls.
inline constexpr double kContactTarget_m = 0.003;
static_assert(kContactTarget_m > kClearanceTarget_m && kContactTarget_m > kSynthesisClearance_m,
              "the contact term must not pull a link back inside the clearance");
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

// ---- Energy-based synthesis (AnnealGrasp, refine.h). DexGraspNet's schedule: step size
// 0.005·0.95^⌊k/50⌋, Metropolis temperature 18·0.95^⌊k/30⌋ over 6,000 steps, 4 contacts,
// acceptance E_fc < 0.3 and E_dis < 0.005 (docs/reference.md). A run of N steps compresses both
// periods by N / 6,000 (at least one step), so that it ends as cold as DexGraspNet's: at
// DexGraspNet's periods a 200-step run stays near T = 12 and accepted 95 % of all proposals,
// random contact switches included (measured on data/tiny's objects). ----
inline constexpr int kDexGraspNetSteps = 6000;
inline constexpr int kSynthesisContacts = 4;
inline constexpr double kAnnealInitialTemperature = 18.0;
inline constexpr double kAnnealTemperatureDecay = 0.95;
inline constexpr int kAnnealTemperaturePeriod = 30;
inline constexpr double kAnnealStepDecay = 0.95;
inline constexpr int kAnnealStepPeriod = 50;
inline constexpr double kAcceptForceClosure = 0.3;
inline constexpr double kAcceptDistance_m = 0.005;
// Ours. The annealing starts from an approach pose rather than 0.2 m away, so its steps are twice
// refinement's (1 mm, 0.4 degrees, 1.2 degrees) instead of DexGraspNet's 5 mm.
inline constexpr double kAnnealStepScale = 2.0;
// Ours: per step, one contact link is swapped for a random other link with this probability
// (DexGraspNet re-draws contact points among the hand's candidates; our contacts are links).
inline constexpr double kContactSwitchProbability = 0.2;
// Ours: RMSProp's second-moment decay, and how often the object-inside-hand neighbourhoods follow
// the hand (it moves up to ~2 cm in a run, kObjectNeighbourhood_m is 1 cm).
inline constexpr double kAnnealRmsDecay = 0.99;
inline constexpr int kAnnealNeighbourhoodRefreshSteps = 10;
inline constexpr int kMaxAnnealSteps = 5000;

struct AnnealConfig {
  int steps = 200;
  uint64_t seed = 0;
};

// InvalidArgument naming the field (anneal.steps).
absl::Status ValidateAnnealConfig(const AnnealConfig& config);

struct RefineConfig {
  bool enabled = true;
  // Gradient steps per candidate (see docs/results/neggrasp-small/README.md for the choice).
  int steps = 100;
  // Candidates refined: the first top_k of the final selection's order (all of them at the
  // default N of 16). Choice among refined candidates matters more than depth of refinement: on
  // 149 NegGrasp train-split requests (`full`, data/small), 16 refined at 100 steps held 77
  // grasps against 66 for the top 8 (+7.4 points [+2.0, +13.4], paired); 12 at 100 steps held
  // 71, and the same step budget spent deeper held fewer (4 at 200: 64; 2 at 400: 48), as did 16
  // at 50 steps (54) (docs/results/refine-top-k/).
  int top_k = 16;
  // Estimated penetration (m) under which a refined grasp counts as executable; the final
  // selection prefers such candidates among those equally clear of F. The physics protocol's
  // limit.
  float penetration_tolerance_m = static_cast<float>(physics::kPenetrationThreshold_m);
};

// InvalidArgument naming the field (in proto/negrasp/v1/common.proto's names: refine.steps, ...).
absl::Status ValidateRefineConfig(const RefineConfig& config);

}  // namespace negrasp::refine
