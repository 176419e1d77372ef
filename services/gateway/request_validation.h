#pragma once
// Validation of what robot software sends the gateway, before any stage runs. Every failure is
// INVALID_ARGUMENT with a message naming the field ("object.points.xyz[7]: not finite").
// The limits are explicit and shared with the tests.

#include "absl/status/status.h"
#include "common/steering/steering_config.h"
#include "negrasp/v1/common.pb.h"
#include "negrasp/v1/gateway.pb.h"
#include "proto/request_limits.h"

namespace negrasp::gateway {

inline constexpr int kMaxPoints = v1::kMaxObjectPoints;
inline constexpr int kMaxMeshVertices = 200000;
inline constexpr int kMaxMeshTriangles = 400000;
inline constexpr int kMaxInstructionChars = v1::kMaxInstructionChars;
inline constexpr int kMaxCategoryChars = v1::kMaxCategoryChars;
inline constexpr int kMaxRequestIdChars = 128;
// The sampler's own bounds (common/steering), checked here too so bad knobs fail at the edge.
inline constexpr int kMaxParticles = steering::kMaxParticles;
inline constexpr int kMaxSteps = steering::kMaxSteps;

absl::Status ValidatePointCloud(const v1::PointCloud& cloud, const char* field, bool required);
absl::Status ValidateMesh(const v1::Mesh& mesh, const char* field);
// Also the object's size and position: the largest side of each of the mesh's and the points'
// bounding boxes within [v1::kMinObjectExtent_m, v1::kMaxObjectExtent_m] (a mesh in millimetres
// is named as such) and every coordinate within v1::kMaxObjectCoordinate_m.
absl::Status ValidateObject(const v1::ObjectModel& object);
absl::Status ValidateSteering(const v1::SteeringConfig& steering);
absl::Status ValidateHandPose(const v1::HandPose& pose, const char* field);
// Checks the whole request; `has_example` says whether a built-in example object may stand in
// for an object with neither mesh nor points.
absl::Status ValidateGraspRequest(const v1::GraspRequest& request);

}  // namespace negrasp::gateway
