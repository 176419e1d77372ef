#pragma once
// Checks of negrasp.v1 messages that more than one service applies, so the gateway, the sampler
// and physics give the same answer with the same words:
//   * object geometry on the way in: every coordinate within kMaxObjectCoordinate_m, and (at
//     the gateway) a bounding box whose largest side is a size a ShadowHand can grasp, with the
//     likely unit named when it is not ("extent 60 m: is the mesh in millimetres? scale by
//     0.001");
//   * numbers on the way out: a pose, a contact or a physics result with a NaN or an infinity
//     never leaves a service (the caller turns the status into INTERNAL).
//
//   RETURN_IF_ERROR(convert::CheckObjectCoordinates(mesh.vertices(), "object.mesh.vertices"));
//   if (absl::Status s = convert::CheckFinite(particle.pose(), "pose"); !s.ok()) ...
//
// Input checks return INVALID_ARGUMENT and output checks FAILED_PRECONDITION naming the field
// ("particles[3].pose.joints[5]: nan"); callers decide what an output failure becomes.

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "negrasp/v1/common.pb.h"
#include "negrasp/v1/physics.pb.h"
#include "proto/request_limits.h"

namespace negrasp::convert {

// The words every service puts in the INTERNAL status of a result it refuses for a NaN or an
// infinity, so the gateway can count a worker's refusal like its own.
inline constexpr char kNonFiniteResult[] = "a non-finite number in the result";

// Largest side of the axis-aligned bounding box of packed x, y, z values, metres (computed in
// double); 0 for fewer than one point. REQUIRES: every value finite.
double BoundingBoxExtent_m(const google::protobuf::RepeatedField<float>& xyz);

// INVALID_ARGUMENT "field[i]: ..." for the first value that is not finite or whose magnitude
// exceeds v1::kMaxObjectCoordinate_m.
absl::Status CheckObjectCoordinates(const google::protobuf::RepeatedField<float>& xyz,
                                    absl::string_view field);

// INVALID_ARGUMENT naming `field` when the look-ahead trajectories of N particles over S steps
// would exceed v1::kMaxLookaheadValues ("N 256 x S 31 x 34 values exceed ...").
absl::Status CheckLookaheadSize(int num_particles, int num_steps, absl::string_view field);

// Relative slack on the extent range: the coordinates are floats, so a 1 cm cube written as
// +-0.005f measures 0.00999999977 m.
inline constexpr double kExtentFloatSlack = 1e-6;

// INVALID_ARGUMENT naming `field` when the bounding box's largest side is outside
// [v1::kMinObjectExtent_m, v1::kMaxObjectExtent_m] (give or take kExtentFloatSlack), with the unit
// the values were most likely written in when rescaling by 0.001 (millimetres) or 0.01
// (centimetres) fits. No-op without points. REQUIRES: every value finite.
absl::Status CheckObjectExtent(const google::protobuf::RepeatedField<float>& xyz,
                               absl::string_view field);

// FAILED_PRECONDITION "field.translation[0]: nan" for the first non-finite number.
absl::Status CheckFinite(const v1::HandPose& pose, absl::string_view field);
absl::Status CheckFinite(const v1::ContactSlot& contact, absl::string_view field);
absl::Status CheckFinite(const v1::PoseResult& result, absl::string_view field);
// FAILED_PRECONDITION "field[i]: nan" for the first non-finite value of a packed float field.
absl::Status CheckFinite(const google::protobuf::RepeatedField<float>& values,
                         absl::string_view field);

}  // namespace negrasp::convert
