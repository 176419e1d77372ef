#pragma once
// ShadowHand: the kinematic and collision model of the wrist-free right ShadowHand used by
// DexGraspNet / DexGYS (docs/reference.md, ShadowHand), in one place: joint order, names and
// limits, the body tree, the 17 link-classification links, per-link collision shapes (capsules,
// boxes), a fixed set of hand surface points, and forward kinematics in two flavours:
//   * a batched, differentiable libtorch path (sampler guidance, metrics, synthesis energies);
//   * a plain double-precision Eigen path (physics worker, contact records), which agrees with
//     the torch path to float precision (tested).
//
// Grasp vector (DexGYS, 28 floats): translation t (3, metres), axis-angle aa (3, radians),
// 22 joint angles (radians) in the order of JointName(). A point p_hand in the palm frame maps to
// the object frame as p_obj = R(aa) * p_hand + t.
//
//   const ShadowHandModel& hand = ShadowHandModel::Default();
//   torch::Tensor pose = torch::zeros({8, kPoseDim});            // [B, 28] float
//   torch::Tensor frames = hand.LinkTransforms(pose);            // [B, 17, 4, 4]
//   torch::Tensor points = hand.SurfacePoints(pose);             // [B, P, 3], differentiable
//   auto links = hand.LinkTransformsEigen(pose28_double);        // std::array<Isometry3d, 17>
//
// What it is not: a dynamics model (no masses, no tendon coupling of J0/J1; all 22 joints are
// independent, as in the datasets).
//
// Thread safety: ShadowHandModel is immutable after construction; all const methods may be called
// concurrently. Default() is initialised once, thread-safely.
//
// Torch is kept out of this header: at::Tensor (== torch::Tensor) is only forward-declared.
// Callers of the torch methods include <torch/types.h> (or torch.h) themselves. Libraries:
// negrasp_hand_kinematics (tables, plain path, no libtorch) and negrasp_hand (adds the torch
// methods). Torch methods throw c10::Error on malformed input (wrong shape): catch at the edge.

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <mutex>
#include <string_view>
#include <vector>

#include "common/geometry/triangle_mesh.h"
#include "common/hand/pose_layout.h"

namespace at {
class Tensor;
}  // namespace at

namespace negrasp::hand {

// ---- Sizes (docs/reference.md, ShadowHand) ----
// kNumJoints (22), kPoseDim (28: translation 3 + axis-angle 3 + joints 22), the offsets of the
// three blocks, kNumLinks (17) and kNoLink live in pose_layout.h, the one home of the layout.

// Link indices in the link-classification order.
enum LinkIndex : int {
  kPalm = 0,
  kFfProximal = 1,
  kFfMiddle = 2,
  kFfDistal = 3,
  kMfProximal = 4,
  kMfMiddle = 5,
  kMfDistal = 6,
  kRfProximal = 7,
  kRfMiddle = 8,
  kRfDistal = 9,
  kLfMetacarpal = 10,
  kLfProximal = 11,
  kLfMiddle = 12,
  kLfDistal = 13,
  kThProximal = 14,
  kThMiddle = 15,
  kThDistal = 16,
};

// DexGYS pose normalisation to [-1, 1] (docs/reference.md, ShadowHand, "Pose normalisation").
inline constexpr double kTranslationRange_m = 0.22;
inline constexpr double kRotationRange_rad = 3.14159265358979323846;

// ---- Joint and link tables ----
// Joint i: name ("FFJ3", ...), lower and upper limit in radians.
std::string_view JointName(int joint);
double JointLower(int joint);  // rad
double JointUpper(int joint);  // rad
const std::array<double, kNumJoints>& JointLowerLimits();
const std::array<double, kNumJoints>& JointUpperLimits();
// Local joint axis (unit vector in the child body frame).
Eigen::Vector3d JointAxis(int joint);
// Link name in the classification order: "palm", "ffproximal", ..., "thdistal"; "none" for 17.
std::string_view LinkName(int link);
// Index of a link name (as LinkName spells it), or -1.
int LinkFromName(std::string_view name);
// Index of a joint name ("FFJ3"...), or -1.
int JointFromName(std::string_view name);

// DexGraspNet's canonical initial joint vector mu, radians (docs/reference.md, DexGraspNet's
// grasp energy).
const std::array<double, kNumJoints>& CanonicalJoints();

// ---- Pose normalisation (DexGYS): translation / 0.22 m, axis-angle / pi, joints mapped
// linearly from [lower, upper] to [-1, 1]. Denormalise is the exact inverse. ----
void NormalizePose(const double* pose28, double* out28);
void DenormalizePose(const double* normalized28, double* out28);
// Batched torch versions, [.., 28] float -> same shape; differentiable.
at::Tensor NormalizePose(const at::Tensor& pose);
at::Tensor DenormalizePose(const at::Tensor& normalized);

// ---- Collision geometry ----
// One collision primitive in its link frame.
struct CollisionShape {
  enum class Type { kCapsule, kBox };
  Type type = Type::kCapsule;
  int link = 0;  // link index in [0, 17)
  // Capsule: segment from (0,0,0) to (0,0,length_m) in the link frame, radius radius_m.
  double radius_m = 0.0;
  double length_m = 0.0;
  // Box: centre and half extents in the link frame (axis-aligned in the link frame).
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
};

// Signed distance (m) from point `p` (in the shape's link frame) to the shape's surface:
// negative inside. Exact for capsules and boxes.
double SignedDistanceToShape(const CollisionShape& shape, const Eigen::Vector3d& p);

class ShadowHandModel {
 public:
  // The model of docs/reference.md (ShadowHand) with its default surface point set. Built on
  // first use.
  static const ShadowHandModel& Default();

  ~ShadowHandModel();
  ShadowHandModel(const ShadowHandModel&) = delete;
  ShadowHandModel& operator=(const ShadowHandModel&) = delete;

  // --- torch path (float32 or float64; results follow the pose's dtype and device; tested on
  // the CPU only: the installed libtorch has no CUDA libraries) ---
  // pose [B, 28] -> [B, 17, 4, 4] link frames in the object frame. Differentiable in the pose.
  at::Tensor LinkTransforms(const at::Tensor& pose) const;
  // pose [B, 28] -> [B, P, 3] hand surface points in the object frame. Differentiable.
  at::Tensor SurfacePoints(const at::Tensor& pose) const;
  // [P] int64: link index of each surface point (CPU tensor).
  const at::Tensor& SurfacePointLinks() const;
  // [P, 3] float32 surface points in their link frames (CPU tensor).
  const at::Tensor& SurfacePointsLocal() const;
  // Signed distance (m, negative inside) of points [B, P, 3] to every collision shape placed by
  // link frames [B, 17, 4, 4] (LinkTransforms): [B, P, K] with K = CollisionShapes().size(), the
  // torch form of SignedDistanceToShape (tested against it). Differentiable in both inputs.
  at::Tensor ShapeSignedDistances(const at::Tensor& frames, const at::Tensor& points) const;
  // Same pose with the 22 joints clamped to their limits (not differentiable at the limits).
  at::Tensor ClampJoints(const at::Tensor& pose) const;
  // E_joints of DexGraspNet: per pose sum over joints of max(0, q - upper) + max(0, lower - q),
  // radians. pose [B, 28] -> [B]. Differentiable.
  at::Tensor JointLimitViolation(const at::Tensor& pose) const;

  // --- plain path ---
  // Link frames (object frame) for one pose of 28 doubles.
  std::array<Eigen::Isometry3d, kNumLinks> LinkTransformsEigen(const double* pose28) const;
  // Surface points (object frame) for one pose, same order as SurfacePointLinks().
  std::vector<Eigen::Vector3d> SurfacePointsEigen(const double* pose28) const;
  // Jacobian d point / d joints (3 x 22, metres per radian) of a point rigidly attached to
  // `link`, given in the object frame at this pose: column j is axis_j x (point - origin_j) for
  // the joints on the link's chain, zero otherwise. For squeezing fingers toward contacts
  // (docs/reference.md, Physics validation) without libtorch.
  Eigen::Matrix<double, 3, kNumJoints> PointJacobianEigen(const double* pose28, int link,
                                                          const Eigen::Vector3d& point) const;
  // Gradient of a scalar energy E with respect to the 28 pose values, from what E's gradient does
  // to points rigidly attached to the links: per link, the force F_l = Σ dE/dx and the moment
  // M_l = Σ x × dE/dx over its points x (object frame). Translation: Σ F_l. Joint j (world axis
  // a_j at origin o_j): a_j · Σ_{links below j} (M_l − o_j × F_l). Axis-angle: the left Jacobian
  // of SO(3) at aa, transposed, times the world torque Σ (M_l − t × F_l). The same numbers as
  // libtorch autograd through LinkTransforms (tested), without its per-op cost.
  std::array<double, kPoseDim> PoseGradientFromLinkWrenchesEigen(
      const double* pose28, const std::array<Eigen::Vector3d, kNumLinks>& force,
      const std::array<Eigen::Vector3d, kNumLinks>& moment) const;
  // Surface points in link frames and their links (the fixed set the torch path uses).
  const std::vector<Eigen::Vector3d>& surface_points_local() const { return points_local_; }
  const std::vector<int>& surface_point_links() const { return point_links_; }
  int num_surface_points() const { return static_cast<int>(point_links_.size()); }

  // Collision shapes of all links, link frames; the palm has two boxes, every other link one
  // shape. Ordered by link.
  const std::vector<CollisionShape>& CollisionShapes() const { return shapes_; }
  // Watertight triangle mesh of the posed collision shapes in the object frame, face labels =
  // link index, part_names = link names. `segments` controls capsule tessellation.
  geometry::TriangleMesh PosedMesh(const float* pose28, int segments = 16) const;
  geometry::TriangleMesh PosedMesh(const double* pose28, int segments = 16) const;

  // Joint positions with the 22 joints clamped to limits, plain path.
  static void ClampJointsInPlace(double* pose28);

 private:
  ShadowHandModel();
  // Torch constants, built on first use of a torch method (shadow_hand_torch.cc), so that the
  // plain path links without libtorch.
  struct TorchData;
  const TorchData& torch_data() const;
  std::shared_ptr<const TorchData> BuildTorchData() const;

  std::vector<CollisionShape> shapes_;
  std::vector<Eigen::Vector3d> points_local_;
  std::vector<int> point_links_;
  mutable std::once_flag torch_once_;
  mutable std::shared_ptr<const TorchData> torch_;  // shared_ptr: deleter bound where built
};

}  // namespace negrasp::hand
