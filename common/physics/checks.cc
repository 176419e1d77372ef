// Input checks of PhysicsValidator::Validate: INVALID_ARGUMENT naming the
// offending field, in the field names of physics.proto (object.mesh.*,
// poses[i].*, config.*).

#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/hand/shadow_hand.h"
#include "common/physics/physics_validator.h"
#include "common/status/field_error.h"

namespace negrasp::physics {
namespace {

bool Finite(const Eigen::Vector3f& v) { return v.allFinite(); }

}  // namespace

absl::Status CheckMesh(const geometry::TriangleMesh& mesh) {
  if (mesh.vertices.empty()) {
    return status::InvalidFieldError("object.mesh.vertices", "object.mesh.vertices is empty");
  }
  if (mesh.triangles.empty()) {
    return status::InvalidFieldError("object.mesh.triangles",
                                     "object.mesh.triangles is empty (no triangles)");
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!Finite(mesh.vertices[i])) {
      return status::InvalidFieldError(absl::StrCat("object.mesh.vertices[", i, "]"),
                                       absl::StrCat("object.mesh.vertices[", i, "] is not finite"));
    }
  }
  const int64_t n = static_cast<int64_t>(mesh.vertices.size());
  double area_m2 = 0.0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (tri[k] < 0 || tri[k] >= n) {
        return status::InvalidFieldError(
            absl::StrCat("object.mesh.triangles[", 3 * t + k, "]"),
            absl::StrCat("object.mesh.triangles[", 3 * t + k, "] = ", tri[k], " is out of range (",
                         n, " vertices)"));
      }
    }
    const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[tri[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[tri[2]].cast<double>();
    area_m2 += 0.5 * (b - a).cross(c - a).norm();
  }
  // 1 mm^2: below this there is nothing a hand could hold.
  if (!(area_m2 > 1e-6)) {
    return status::InvalidFieldError(
        "object.mesh", absl::StrFormat("object.mesh has zero surface area (%.3g m^2): all "
                                       "triangles are degenerate",
                                       area_m2));
  }
  return absl::OkStatus();
}

absl::Status CheckPose(const GraspPose& pose, size_t p) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(pose[hand::kTranslationOffset + k])) {
      return status::InvalidFieldError(
          absl::StrCat("poses[", p, "].translation[", k, "]"),
          absl::StrCat("poses[", p, "].translation[", k, "] is not finite"));
    }
    if (!std::isfinite(pose[hand::kRotationOffset + k])) {
      return status::InvalidFieldError(
          absl::StrCat("poses[", p, "].axis_angle[", k, "]"),
          absl::StrCat("poses[", p, "].axis_angle[", k, "] is not finite"));
    }
  }
  for (int j = 0; j < hand::kNumJoints; ++j) {
    const double q = pose[hand::kJointOffset + j];
    if (!std::isfinite(q)) {
      return status::InvalidFieldError(
          absl::StrCat("poses[", p, "].joints[", j, "]"),
          absl::StrCat("poses[", p, "].joints[", j, "] (", std::string(hand::JointName(j)),
                       ") is not finite"));
    }
    const double lo = hand::JointLower(j), hi = hand::JointUpper(j);
    if (q < lo - kJointLimitTolerance_rad || q > hi + kJointLimitTolerance_rad) {
      return status::InvalidFieldError(
          absl::StrCat("poses[", p, "].joints[", j, "]"),
          absl::StrFormat("poses[%d].joints[%d] (%s) = %.4f rad is outside "
                          "its limits [%.3f, %.3f] "
                          "(tolerance %.3f rad)",
                          p, j, std::string(hand::JointName(j)), q, lo, hi,
                          kJointLimitTolerance_rad));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckPoses(absl::Span<const GraspPose> poses) {
  if (static_cast<int>(poses.size()) > kMaxPosesPerCall) {
    return status::InvalidFieldError(
        "poses", absl::StrCat("poses has ", poses.size(), " entries; at most ", kMaxPosesPerCall,
                              " per call"));
  }
  for (size_t p = 0; p < poses.size(); ++p) {
    if (absl::Status s = CheckPose(poses[p], p); !s.ok()) return s;
  }
  return absl::OkStatus();
}

std::vector<int> ClampToJointLimits(GraspPose* pose) {
  std::vector<int> moved;
  for (int j = 0; j < hand::kNumJoints; ++j) {
    double& q = (*pose)[hand::kJointOffset + j];
    const double lo = hand::JointLower(j), hi = hand::JointUpper(j);
    if (q < lo || q > hi) {  // NaN compares false and stays for CheckPose to report.
      q = q < lo ? lo : hi;
      moved.push_back(j);
    }
  }
  return moved;
}

absl::Status CheckConfig(const SimConfig& c) {
  auto positive = [](double v, const char* name) -> absl::Status {
    if (!(std::isfinite(v) && v > 0)) {
      return status::InvalidFieldError(
          absl::StrCat("config.", name),
          absl::StrCat("config.", name, " must be finite and > 0, got ", v));
    }
    return absl::OkStatus();
  };
  auto non_negative = [](double v, const char* name) -> absl::Status {
    if (!(std::isfinite(v) && v >= 0)) {
      return status::InvalidFieldError(
          absl::StrCat("config.", name),
          absl::StrCat("config.", name, " must be finite and >= 0, got ", v));
    }
    return absl::OkStatus();
  };
  if (absl::Status s = non_negative(c.friction, "friction"); !s.ok()) return s;
  if (absl::Status s = positive(c.object_density_kg_m3, "object_density_kg_m3"); !s.ok()) {
    return s;
  }
  if (absl::Status s = positive(c.time_step_s, "time_step_s"); !s.ok()) return s;
  if (absl::Status s = positive(c.displacement_threshold_m, "displacement_threshold_m"); !s.ok()) {
    return s;
  }
  if (absl::Status s = positive(c.penetration_threshold_m, "penetration_threshold_m"); !s.ok()) {
    return s;
  }
  if (absl::Status s = non_negative(c.squeeze_depth_m, "squeeze_depth_m"); !s.ok()) return s;
  if (absl::Status s = non_negative(c.squeeze_reach_m, "squeeze_reach_m"); !s.ok()) return s;
  if (absl::Status s = positive(c.contact_stiffness_N_m, "contact_stiffness_N_m"); !s.ok()) {
    return s;
  }
  if (absl::Status s = non_negative(c.contact_damping_N_s_m, "contact_damping_N_s_m"); !s.ok()) {
    return s;
  }
  // 10000 control steps (~3 minutes simulated) bounds the work of one call.
  if (c.steps < 1 || c.steps > 10000) {
    return status::InvalidFieldError(
        "config.steps", absl::StrCat("config.steps must be in [1, 10000], got ", c.steps));
  }
  if (c.substeps < 1 || c.substeps > 100) {
    return status::InvalidFieldError(
        "config.substeps", absl::StrCat("config.substeps must be in [1, 100], got ", c.substeps));
  }
  if (c.time_step_s > 0.1) {
    return status::InvalidFieldError(
        "config.time_step_s",
        absl::StrCat("config.time_step_s must be <= 0.1 s, got ", c.time_step_s));
  }
  return absl::OkStatus();
}

}  // namespace negrasp::physics
