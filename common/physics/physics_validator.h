#pragma once
// PhysicsValidator: is a ShadowHand grasp physically stable on an object? The
// Isaac Gym protocol of DexGraspNet (docs/reference.md, Physics validation; constants in
// protocol.h) run in ODE: the hand is fixed, posed by forward kinematics
// (common/hand) as kinematic capsules and boxes and squeezed 1 mm into the
// object; the object is a free trimesh body with density 500 kg/m^3 and
// friction 3.0; gravity acts along +-x, +-y, +-z of the object frame in six
// independent runs of 1.67 s. The paper's TSR (Appendix "Metrics") takes
// Stable_i from this test.
//
//   std::unique_ptr<PhysicsValidator> validator = NewOdePhysicsValidator();
//   ASSIGN_OR_RETURN(std::vector<PoseResult> results,
//                    validator->Validate(object_mesh, poses, SimConfig{}));
//   if (results[0].stable) ...
//
//   // or, in-process without keeping a validator (dataset generation):
//   ASSIGN_OR_RETURN(auto results, ValidateGrasps(object_mesh, poses));
//
// Results are deterministic: the same inputs give bit-identical outputs,
// whatever the thread count. Bad input (degenerate mesh, non-finite pose,
// joints outside limits, > 64 poses) gives INVALID_ARGUMENT naming the field; a
// simulation that blows up is reported as an unstable pose with a reason.
//
// What it is not: a dynamics model of the hand (no joint drive, no tendon
// coupling) or a penetration metric for evaluation (see
// common/hand/hand_object.h for DexGYS's).
//
// Thread safety: Validate may be called concurrently from many threads. ODE's process globals
// serialise the simulation itself (ode_validator.cc), so one process runs about one core's worth
// of ODE work; scale throughput with replicas of the service.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/geometry/triangle_mesh.h"
#include "common/hand/pose_layout.h"
#include "common/physics/protocol.h"

namespace negrasp::physics {

// A grasp: translation (3, m), axis-angle (3, rad), 22 joints (rad) in the
// DexGraspNet order (docs/reference.md, ShadowHand; common/hand kPoseDim).
using GraspPose = std::array<double, hand::kPoseDim>;

enum class StabilityCriterion {
  // DexGraspNet: contact remains in all six runs, and max penetration below the
  // threshold.
  kContact,
  // GenDexGrasp / MultiDex: the object moves less than the threshold in every
  // direction.
  kDisplacement,
};

// Settings of one Validate call; the defaults are the protocol of protocol.h.
struct SimConfig {
  StabilityCriterion criterion = StabilityCriterion::kContact;
  double friction = kFriction;
  double object_density_kg_m3 = kObjectDensity_kg_m3;
  int steps = kStepsPerDirection;  // control steps per direction
  int substeps = kSubsteps;        // physics substeps per control step
  double time_step_s = kTimeStep_s;
  double displacement_threshold_m = kDisplacementThreshold_m;
  double penetration_threshold_m = kPenetrationThreshold_m;
  double squeeze_depth_m = kSqueezeDepth_m;
  double squeeze_reach_m = kSqueezeReach_m;
  double contact_stiffness_N_m = kContactStiffness_N_m;
  double contact_damping_N_s_m = kContactDamping_N_s_m;
  // Stop a run once the object has fallen clear (protocol.h): exact, it changes no outcome;
  // off gives the full-length simulation (no exit at all, whatever rest_exit says).
  bool early_exit = true;
  // With early_exit, also stop a run once the object is at rest (protocol.h). Not exact: a grasp at
  // rest after 1/3 s can still slip later, so it may call unstable grasps stable (3.8 % of a
  // data/small sample, docs/results/sampler-profile); off by default, for callers that trade that
  // for about half the CPU.
  bool rest_exit = false;
};

// One gravity direction.
struct DirectionResult {
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // unit vector, object frame
  double displacement_m = 0.0;                        // COM displacement at the end of the run
  double rotation_rad = 0.0;   // rotation angle of the object at the end of the run
  int contact_count = 0;       // hand links touching the object at the end of the run
  bool held = false;           // this direction passes the criterion
  std::string failure;         // why not held ("lost contact", "moved 3.1 cm", ...), or ""
  int substeps_simulated = 0;  // < the full count when an early exit fired
};

struct PoseResult {
  bool stable = false;
  double max_penetration_m = 0.0;  // initial hand-object penetration (FCL), metres
  int deepest_link = -1;           // link index of that penetration (common/hand), -1 if none
  std::array<DirectionResult, kNumDirections> directions;
  int directions_held = 0;
  std::string reason;       // why unstable, "" when stable
  double sim_time_s = 0.0;  // worker wall-clock seconds spent on this pose (FK, squeeze, 6 runs)
};

class PhysicsValidator {
 public:
  virtual ~PhysicsValidator() = default;
  // Simulates every pose under the six directions. The mesh is in the object
  // frame, metres.
  virtual absl::StatusOr<std::vector<PoseResult>> Validate(const geometry::TriangleMesh& object,
                                                           absl::Span<const GraspPose> poses,
                                                           const SimConfig& config) const = 0;
};

struct OdeValidatorOptions {
  // Worker threads running the (pose, direction) simulations; 0 = the machine's
  // cores, at most kNumDirections.
  int num_threads = 0;
};
std::unique_ptr<PhysicsValidator> NewOdePhysicsValidator(OdeValidatorOptions options = {});

// The plain library call: Validate on a process-wide ODE validator (created on
// first use).
absl::StatusOr<std::vector<PoseResult>> ValidateGrasps(const geometry::TriangleMesh& object,
                                                       absl::Span<const GraspPose> poses,
                                                       const SimConfig& config = {});

// ---- Input checks (used by Validate; public so callers can check before queueing) ----
// INVALID_ARGUMENT naming the field ("object.mesh.vertices[12]", "poses[3].joints[5]", ...).
absl::Status CheckMesh(const geometry::TriangleMesh& mesh);
absl::Status CheckPoses(absl::Span<const GraspPose> poses);
// One pose of CheckPoses, named poses[index].*: finite values, joints within their limits
// (kJointLimitTolerance_rad). PhysicsService uses it to give each pose of a batch its own status.
absl::Status CheckPose(const GraspPose& pose, size_t index);
// Moves every joint outside its limits onto the nearest limit; returns the joints moved (0..21).
// A NaN joint is left for CheckPose to report.
std::vector<int> ClampToJointLimits(GraspPose* pose);
absl::Status CheckConfig(const SimConfig& config);

}  // namespace negrasp::physics
