#pragma once
// The physics-validation protocol: every constant of the stability test, in one place, with its
// source. The simulation follows the Isaac Gym protocol of DexGraspNet
// (`grasp_generation/utils/isaac_validator.py`, docs/reference.md, Physics validation), which the
// paper's TSR uses through DextER (paper, Appendix "Metrics": TSR_i = Stable_i * (1 - Viol_i)),
// re-expressed for ODE 0.16 with a kinematic hand. Where ODE needs a number Isaac Gym does not
// have (contact stiffness, solver iterations, early exits), the choice and its reason are written
// beside it.
//
// What it is not: per-request settings. SimConfig (physics_validator.h) starts from these
// defaults and the service lets callers override a few of them.

#include "common/scores/contact_threshold.h"

namespace negrasp::physics {

// ---- Isaac Gym protocol of DexGraspNet (docs/reference.md, Physics validation) ----
// Object density, kg/m^3; the mass and inertia follow from the mesh volume.
inline constexpr double kObjectDensity_kg_m3 = 500.0;
// Coulomb friction coefficient on hand and object (DexGraspNet sets 3.0 on both; ODE takes one
// coefficient per contact, so the pair uses 3.0).
inline constexpr double kFriction = 3.0;
// Control time step (s), physics substeps per control step, control steps per direction:
// 100 steps of 1/60 s = 1.67 s of simulated time under each gravity direction.
inline constexpr double kTimeStep_s = 1.0 / 60.0;
inline constexpr int kSubsteps = 2;
inline constexpr int kStepsPerDirection = 100;
// Gravity magnitude, m/s^2. DexGraspNet applies the six directions as gravity along +-x, +-y,
// +-z of the object frame (the hand is fixed, so this equals rotating the whole scene).
inline constexpr double kGravity_m_s2 = 9.81;
inline constexpr int kNumDirections = 6;
// Direction i: axis i / 2 (x, y, z), sign + for even i. Order: +x, -x, +y, -y, +z, -z.
inline constexpr double kDirections[kNumDirections][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                                          {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

// ---- Success criteria (docs/reference.md, Physics validation) ----
// Default, DexGraspNet: hand-object contact remains at the end of all six runs, and the grasp
// is valid only if the initial hand-object penetration (FCL, max over the hand shapes) is below
// this depth, metres. The penetration gate applies to both criteria.
inline constexpr double kPenetrationThreshold_m = 0.001;
// Variant, GenDexGrasp / MultiDex: the object moves less than this in every direction, metres.
inline constexpr double kDisplacementThreshold_m = 0.02;

// ---- Squeeze (docs/reference.md, Physics validation: fingers squeezed 1 mm along the contact
// normal) ----
// DexGraspNet drives each link whose nearest surface point is in contact 1 mm further along the
// contact normal. The hand here is kinematic (no joint drive), so the squeeze is applied to the
// collision geometry directly: every hand shape within kSqueezeReach_m of the object is moved
// along its contact normal (from ODE's collision of the shape inflated by the reach) until it
// overlaps the object by kSqueezeDepth_m; shapes already deeper stay where they are. The overlap
// then acts through the contact spring below, playing the role of the position drive pressing
// past the surface.
inline constexpr double kSqueezeDepth_m = 0.001;
// Reach of the squeeze, metres. DexGraspNet's optimised grasps sit on the surface (E_dis drives
// contacts to < 1 mm); learned grasps stop a few millimetres short, which Isaac Gym's position
// drive would close. We use the paper's single contact threshold τ_v, 4 mm (paper, Sec.
// "Metrics"), scores::kContactThresholdM, held here in double as ODE takes it (the float's
// widening would move the reach by 2e-10 m and every verdict's rounding with it).
inline constexpr double kSqueezeReach_m = 0.004;
static_assert(static_cast<float>(kSqueezeReach_m) == scores::kContactThresholdM,
              "the squeeze reach is the contact threshold");

// ---- ODE contact model (our choice; Isaac Gym's rigid contacts have no direct equivalent) ----
// Each hand shape touching the object is a damped spring: soft ERP/CFM set from stiffness k and
// damping c per substep h (ERP = h k / (h k + c), CFM = 1 / (h k + c), the ODE manual's spring
// mapping), shared among the shape's contact points so the force does not depend on how many
// triangles ODE reports. k = 5e3 N/m presses 5 N per shape for the 1 mm squeeze: an enveloping
// grasp holds a 0.1-0.5 kg object (about 1-5 N weight, friction 3) with margin, while a
// two-finger pinch slips or swings under an unfavourable direction. c is just below critical
// damping for one shape on the dataset's object masses (2 sqrt(k m) = 45 N s/m at m = 0.1 kg).
inline constexpr double kContactStiffness_N_m = 5.0e3;
inline constexpr double kContactDamping_N_s_m = 30.0;
// Contact points per hand shape and object pair each substep, and QuickStep iterations. Tuned
// together (physics_bench): 2 points x 40 iterations lets a held object come to rest (below)
// with the least work; with 20 or 30 iterations the solver's jitter keeps it from resting.
inline constexpr int kMaxContactsPerShape = 2;
inline constexpr int kSolverIterations = 40;

// ---- Early exits (ours) ----
// Falling clear (SimConfig.early_exit, on by default; exact): no contact, the object's extent
// lies wholly beyond the hand along gravity and it moves along gravity. It can never touch the
// hand again, so the remaining free fall is extrapolated exactly as ODE's semi-implicit Euler
// integrator would compute it.
// At rest (SimConfig.rest_exit, off by default; NOT exact): the run stops once the object,
// still touching the hand, has moved less than kRestDisplacement_m and turned less than
// kRestRotation_rad over the last kRestWindowSubsteps substeps (1/6 s; checked from 1/3 s on).
// The premise, that a grasp at rest stays at rest under constant gravity, fails here: held
// objects creep (0.1-1 mm/s under the soft contacts, below the tolerance) until a contact runs
// off a link and the grasp slips. On every 4th grasp of data/small, 19 of 500 poses held at
// rest by this rule lose contact later in the full run (first at substeps 74 to 200 of 200),
// and no earlier or stricter window tried avoids it (docs/results/sampler-profile, physics).
// The solver leaves a little jitter, hence a window, not a speed.
inline constexpr int kRestWindowSubsteps = 20;
inline constexpr double kRestDisplacement_m = 2e-4;
inline constexpr double kRestRotation_rad = 0.01;

// ---- Divergence (reported as unstable with a reason, never a crash) ----
// Ejected: faster than free fall could make it (g t) by this margin, m/s.
inline constexpr double kEjectSpeedMargin_m_s = 2.0;
// Any coordinate beyond this distance from its start, metres, also counts as diverged.
inline constexpr double kDivergedDistance_m = 100.0;

// ---- Input limits (physics.proto) ----
inline constexpr int kMaxPosesPerCall = 64;
// Joint angles may exceed their limits by this much (rad) and are clamped; beyond it the input
// is rejected. Learned grasps overshoot the limits by rounding after de-normalisation.
inline constexpr double kJointLimitTolerance_rad = 0.02;

}  // namespace negrasp::physics
