#pragma once
// DexGraspNet grasp records -> the project's grasp vector, so published DexGraspNet grasps can be
// sent to PhysicsValidator.Validate (or compared with ours). A record is one entry of a
// DexGraspNet result file (`<object_code>.npy`, a list of dicts), written as JSON:
//
//   {"scale": 0.08,
//    "qpos": {"WRJTx": 0.01, "WRJTy": -0.09, "WRJTz": 0.02,        // palm translation, m
//             "WRJRx": 1.2, "WRJRy": 0.1, "WRJRz": -2.9,           // palm rotation, sxyz Euler
//             "robot0:FFJ3": 0.1, ..., "robot0:THJ0": 0.4}}        // the 22 joints, rad
//
//   ASSIGN_OR_RETURN(std::vector<DexGraspNetGrasp> grasps, ParseDexGraspNetJson(text));
//   ScaleMesh(grasps[0].object_scale, request.mutable_object()->mutable_mesh());
//   PoseToProto(grasps[0].pose, request.add_poses());
//
// The facts (key names, Euler convention, joint order, what `scale` scales) are in
// docs/reference.md "DexGraspNet grasp records". Joint angles are passed through unclamped:
// DexGraspNet penalises its limits softly, so some exceed them (ValidateRequest.clamp_to_limits).
// What it is not: a reader of .npy pickles (convert them to JSON with numpy first).

#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/hand/pose_layout.h"
#include "negrasp/v1/common.pb.h"

namespace negrasp::convert {

struct DexGraspNetGrasp {
  // Translation (3, m), axis-angle (3, rad), 22 joints (rad) in HandPose order: the palm frame
  // maps to the object frame as p_obj = R * p_hand + t, as in DexGraspNet.
  std::array<double, hand::kPoseDim> pose{};
  // Factor DexGraspNet applies to the object's normalised mesh (bounding-box centred, inside
  // the unit sphere); multiply the mesh by it to get the object this grasp was made on.
  double object_scale = 1.0;
};

// One record (a JSON object with "qpos" and "scale"), or INVALID_ARGUMENT naming `field` and
// the missing or bad key ("records[2].qpos.robot0:THJ1: missing").
absl::StatusOr<DexGraspNetGrasp> DexGraspNetGraspFromJson(absl::string_view json_text,
                                                          absl::string_view field = "record");
// A JSON list of records, or a single record; fields named records[i].
absl::StatusOr<std::vector<DexGraspNetGrasp>> ParseDexGraspNetJson(absl::string_view json_text);

// The rotation of DexGraspNet's WRJRx/y/z (transforms3d euler2mat, axes "sxyz":
// R = Rz(z) * Ry(y) * Rx(x)) as an axis-angle vector.
std::array<double, 3> AxisAngleFromSxyzEuler(double x_rad, double y_rad, double z_rad);

void PoseToProto(const std::array<double, hand::kPoseDim>& pose, v1::HandPose* out);
// Multiplies every vertex by `scale` (the record's object_scale).
void ScaleMesh(double scale, v1::Mesh* mesh);

}  // namespace negrasp::convert
