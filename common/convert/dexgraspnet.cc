#include "common/convert/dexgraspnet.h"

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "absl/strings/str_cat.h"
#include "common/convert/convert.h"
#include "common/hand/shadow_hand.h"

namespace negrasp::convert {
namespace {

// DexGraspNet's key names (docs/reference.md "DexGraspNet grasp records").
constexpr const char* kTranslationKeys[] = {"WRJTx", "WRJTy", "WRJTz"};
constexpr const char* kRotationKeys[] = {"WRJRx", "WRJRy", "WRJRz"};
constexpr char kJointPrefix[] = "robot0:";

absl::Status Invalid(absl::string_view field, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat(field, ": ", what));
}

absl::StatusOr<double> Number(const nlohmann::json& object, const std::string& key,
                              absl::string_view field) {
  const std::string at = absl::StrCat(field, ".", key);
  const auto it = object.find(key);
  if (it == object.end()) return Invalid(at, "missing");
  if (!it->is_number()) return Invalid(at, absl::StrCat("not a number (", it->dump(), ")"));
  const double value = it->get<double>();
  if (!std::isfinite(value)) return Invalid(at, "not finite");
  return value;
}

absl::StatusOr<DexGraspNetGrasp> FromJson(const nlohmann::json& record, absl::string_view field) {
  if (!record.is_object()) return Invalid(field, "not a JSON object");
  DexGraspNetGrasp grasp;
  absl::StatusOr<double> scale = Number(record, "scale", field);
  if (!scale.ok()) return scale.status();
  if (!(*scale > 0)) return Invalid(absl::StrCat(field, ".scale"), "must be > 0");
  grasp.object_scale = *scale;
  const auto qpos = record.find("qpos");
  if (qpos == record.end() || !qpos->is_object()) {
    return Invalid(absl::StrCat(field, ".qpos"), "missing or not an object");
  }
  const std::string q = absl::StrCat(field, ".qpos");
  double euler[3];
  for (int k = 0; k < 3; ++k) {
    absl::StatusOr<double> t = Number(*qpos, kTranslationKeys[k], q);
    if (!t.ok()) return t.status();
    grasp.pose[hand::kTranslationOffset + k] = *t;
    absl::StatusOr<double> r = Number(*qpos, kRotationKeys[k], q);
    if (!r.ok()) return r.status();
    euler[k] = *r;
  }
  const std::array<double, 3> aa = AxisAngleFromSxyzEuler(euler[0], euler[1], euler[2]);
  for (int k = 0; k < 3; ++k) grasp.pose[hand::kRotationOffset + k] = aa[k];
  for (int j = 0; j < hand::kNumJoints; ++j) {
    absl::StatusOr<double> angle =
        Number(*qpos, absl::StrCat(kJointPrefix, std::string(hand::JointName(j))), q);
    if (!angle.ok()) return angle.status();
    grasp.pose[hand::kJointOffset + j] = *angle;
  }
  return grasp;
}

absl::StatusOr<nlohmann::json> ParseJson(absl::string_view text) {
  nlohmann::json parsed = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) return absl::InvalidArgumentError("DexGraspNet records: not JSON");
  return parsed;
}

}  // namespace

std::array<double, 3> AxisAngleFromSxyzEuler(double x_rad, double y_rad, double z_rad) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(z_rad, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(y_rad, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(x_rad, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::AngleAxisd aa(r);
  const Eigen::Vector3d v = aa.axis() * aa.angle();
  return {v.x(), v.y(), v.z()};
}

absl::StatusOr<DexGraspNetGrasp> DexGraspNetGraspFromJson(absl::string_view json_text,
                                                          absl::string_view field) {
  absl::StatusOr<nlohmann::json> parsed = ParseJson(json_text);
  if (!parsed.ok()) return parsed.status();
  return FromJson(*parsed, field);
}

absl::StatusOr<std::vector<DexGraspNetGrasp>> ParseDexGraspNetJson(absl::string_view json_text) {
  absl::StatusOr<nlohmann::json> parsed = ParseJson(json_text);
  if (!parsed.ok()) return parsed.status();
  std::vector<DexGraspNetGrasp> grasps;
  if (parsed->is_object()) {
    absl::StatusOr<DexGraspNetGrasp> one = FromJson(*parsed, "records[0]");
    if (!one.ok()) return one.status();
    grasps.push_back(*one);
    return grasps;
  }
  if (!parsed->is_array()) return Invalid("records", "neither a list nor a record");
  for (size_t i = 0; i < parsed->size(); ++i) {
    absl::StatusOr<DexGraspNetGrasp> g = FromJson((*parsed)[i], absl::StrCat("records[", i, "]"));
    if (!g.ok()) return g.status();
    grasps.push_back(*g);
  }
  return grasps;
}

void PoseToProto(const std::array<double, hand::kPoseDim>& pose, v1::HandPose* out) {
  std::array<float, hand::kPoseDim> f;
  for (size_t i = 0; i < pose.size(); ++i) f[i] = static_cast<float>(pose[i]);
  PoseToProto(f.data(), out);
}

void ScaleMesh(double scale, v1::Mesh* mesh) {
  for (int i = 0; i < mesh->vertices_size(); ++i) {
    mesh->set_vertices(i, static_cast<float>(mesh->vertices(i) * scale));
  }
}

}  // namespace negrasp::convert
