#include "common/convert/message_checks.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/status/field_error.h"
#include "common/status/status_macros.h"

namespace negrasp::convert {
namespace {

using FloatField = google::protobuf::RepeatedField<float>;

absl::Status NotFinite(absl::string_view field, int index, double value) {
  return absl::FailedPreconditionError(absl::StrCat(field, "[", index, "]: ", value));
}

absl::Status CheckFiniteField(const FloatField& values, absl::string_view field) {
  for (int i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) return NotFinite(field, i, values[i]);
  }
  return absl::OkStatus();
}

absl::Status CheckFiniteScalar(double value, absl::string_view field) {
  if (std::isfinite(value)) return absl::OkStatus();
  return absl::FailedPreconditionError(absl::StrCat(field, ": ", value));
}

// The unit a mis-scaled object was most likely written in, as a question for the message, or "".
std::string UnitHint(double extent_m, absl::string_view field) {
  const char* subject = absl::StrContains(field, "mesh") ? "is the mesh" : "are the points";
  const struct {
    double scale;
    const char* unit;
  } kUnits[] = {{0.001, "millimetres"}, {0.01, "centimetres"}};
  for (const auto& u : kUnits) {
    const double rescaled_m = extent_m * u.scale;
    if (rescaled_m >= v1::kMinObjectExtent_m && rescaled_m <= v1::kMaxObjectExtent_m) {
      return absl::StrCat(subject, " in ", u.unit, "? scale by ", u.scale);
    }
  }
  return "";
}

}  // namespace

double BoundingBoxExtent_m(const FloatField& xyz) {
  if (xyz.size() < 3) return 0.0;
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = xyz[k];
  for (int i = 3; i + 2 < xyz.size(); i += 3) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], static_cast<double>(xyz[i + k]));
      hi[k] = std::max(hi[k], static_cast<double>(xyz[i + k]));
    }
  }
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

absl::Status CheckObjectCoordinates(const FloatField& xyz, absl::string_view field) {
  for (int i = 0; i < xyz.size(); ++i) {
    if (!std::isfinite(xyz[i])) {
      return status::InvalidField(absl::StrCat(field, "[", i, "]"), "not finite");
    }
    if (std::fabs(xyz[i]) > v1::kMaxObjectCoordinate_m) {
      return status::InvalidField(
          absl::StrCat(field, "[", i, "]"),
          absl::StrCat(xyz[i], " m is beyond +-", v1::kMaxObjectCoordinate_m,
                       " m (the object frame is centred on the object's bounding box)"));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckObjectExtent(const FloatField& xyz, absl::string_view field) {
  if (xyz.size() < 3) return absl::OkStatus();
  const double extent_m = BoundingBoxExtent_m(xyz);
  if (extent_m >= v1::kMinObjectExtent_m * (1 - kExtentFloatSlack) &&
      extent_m <= v1::kMaxObjectExtent_m * (1 + kExtentFloatSlack)) {
    return absl::OkStatus();
  }
  const std::string range = absl::StrCat("a ShadowHand grasps objects ", v1::kMinObjectExtent_m,
                                         " to ", v1::kMaxObjectExtent_m, " m across");
  const std::string hint = UnitHint(extent_m, field);
  if (hint.empty()) {
    return status::InvalidField(field, absl::StrCat("extent ", extent_m, " m, but ", range));
  }
  return status::InvalidField(field,
                              absl::StrCat("extent ", extent_m, " m: ", hint, " (", range, ")"));
}

absl::Status CheckFinite(const v1::HandPose& pose, absl::string_view field) {
  RETURN_IF_ERROR(CheckFiniteField(pose.translation(), absl::StrCat(field, ".translation")));
  RETURN_IF_ERROR(CheckFiniteField(pose.axis_angle(), absl::StrCat(field, ".axis_angle")));
  return CheckFiniteField(pose.joints(), absl::StrCat(field, ".joints"));
}

absl::Status CheckFinite(const v1::ContactSlot& contact, absl::string_view field) {
  RETURN_IF_ERROR(CheckFiniteField(contact.xyz(), absl::StrCat(field, ".xyz")));
  return CheckFiniteScalar(contact.occupancy(), absl::StrCat(field, ".occupancy"));
}

absl::Status CheckLookaheadSize(int num_particles, int num_steps, absl::string_view field) {
  if (v1::LookaheadValues(num_particles, num_steps) <= v1::kMaxLookaheadValues) {
    return absl::OkStatus();
  }
  return status::InvalidField(
      field, absl::StrCat("N ", num_particles, " x S ", num_steps, " x ",
                          v1::kLookaheadValuesPerParticleStep, " values exceed the limit of ",
                          v1::kMaxLookaheadValues,
                          "; lower steering.num_particles or steering.num_steps"));
}

absl::Status CheckFinite(const FloatField& values, absl::string_view field) {
  return CheckFiniteField(values, field);
}

absl::Status CheckFinite(const v1::PoseResult& result, absl::string_view field) {
  RETURN_IF_ERROR(
      CheckFiniteScalar(result.max_penetration_m(), absl::StrCat(field, ".max_penetration_m")));
  for (int d = 0; d < result.directions_size(); ++d) {
    const v1::DirectionResult& r = result.directions(d);
    const std::string at = absl::StrCat(field, ".directions[", d, "]");
    RETURN_IF_ERROR(CheckFiniteField(r.gravity(), absl::StrCat(at, ".gravity")));
    RETURN_IF_ERROR(CheckFiniteScalar(r.displacement_m(), absl::StrCat(at, ".displacement_m")));
    RETURN_IF_ERROR(CheckFiniteScalar(r.rotation_rad(), absl::StrCat(at, ".rotation_rad")));
  }
  return absl::OkStatus();
}

}  // namespace negrasp::convert
