#include "services/gateway/request_validation.h"

#include <google/protobuf/unknown_field_set.h>

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/convert/message_checks.h"
#include "common/refine/refine_config.h"
#include "common/status/field_error.h"
#include "common/status/status_macros.h"

namespace negrasp::gateway {
namespace {

absl::Status Invalid(absl::string_view field, absl::string_view what) {
  return status::InvalidField(field, what);
}

absl::Status CheckFinite(const google::protobuf::RepeatedField<float>& values,
                         absl::string_view field) {
  for (int i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return Invalid(absl::StrCat(field, "[", i, "]"), "not finite");
    }
  }
  return absl::OkStatus();
}

absl::Status CheckText(const std::string& text, absl::string_view field, size_t max_chars) {
  if (text.size() > max_chars) {
    return Invalid(field, absl::StrCat("longer than ", max_chars, " bytes (", text.size(), ")"));
  }
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\t') {
      return Invalid(field, absl::StrCat("control character 0x", absl::Hex(c), " at byte ", i));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckNoUnknownFields(const google::protobuf::Message& message,
                                  absl::string_view field) {
  const auto& unknown = message.GetReflection()->GetUnknownFields(message);
  if (!unknown.empty()) {
    return Invalid(field, absl::StrCat("unknown field number ", unknown.field(0).number(),
                                       " (client built against a newer contract?)"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidatePointCloud(const v1::PointCloud& cloud, const char* field, bool required) {
  const std::string xyz = absl::StrCat(field, ".xyz");
  if (cloud.xyz_size() % 3 != 0) {
    return Invalid(xyz, absl::StrCat("length ", cloud.xyz_size(), " is not a multiple of 3"));
  }
  const int n = cloud.xyz_size() / 3;
  if (required && n == 0) return Invalid(field, "empty point cloud");
  if (n > kMaxPoints) {
    return Invalid(field, absl::StrCat(n, " points exceed the limit of ", kMaxPoints));
  }
  RETURN_IF_ERROR(CheckFinite(cloud.xyz(), xyz));
  if (cloud.normals_size() != 0 && cloud.normals_size() != cloud.xyz_size()) {
    return Invalid(absl::StrCat(field, ".normals"),
                   absl::StrCat("length ", cloud.normals_size(), " differs from xyz length ",
                                cloud.xyz_size()));
  }
  RETURN_IF_ERROR(CheckFinite(cloud.normals(), absl::StrCat(field, ".normals")));
  // Normals orient the surface for refinement's inside test: a zero vector has no direction.
  for (int i = 0; i + 2 < cloud.normals_size(); i += 3) {
    const float x = cloud.normals(i), y = cloud.normals(i + 1), z = cloud.normals(i + 2);
    if (x * x + y * y + z * z < 1e-12f) {
      return Invalid(absl::StrCat(field, ".normals[", i / 3, "]"), "zero vector");
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateMesh(const v1::Mesh& mesh, const char* field) {
  const std::string vertices = absl::StrCat(field, ".vertices");
  const std::string triangles = absl::StrCat(field, ".triangles");
  if (mesh.vertices_size() % 3 != 0) {
    return Invalid(vertices,
                   absl::StrCat("length ", mesh.vertices_size(), " is not a multiple of 3"));
  }
  if (mesh.triangles_size() % 3 != 0) {
    return Invalid(triangles,
                   absl::StrCat("length ", mesh.triangles_size(), " is not a multiple of 3"));
  }
  const int nv = mesh.vertices_size() / 3;
  if (nv > kMaxMeshVertices) {
    return Invalid(vertices, absl::StrCat(nv, " vertices exceed the limit of ", kMaxMeshVertices));
  }
  if (mesh.triangles_size() / 3 > kMaxMeshTriangles) {
    return Invalid(triangles, absl::StrCat(mesh.triangles_size() / 3,
                                           " triangles exceed the limit of ", kMaxMeshTriangles));
  }
  if (nv > 0 && mesh.triangles_size() == 0) return Invalid(triangles, "mesh has no triangles");
  RETURN_IF_ERROR(CheckFinite(mesh.vertices(), vertices));
  for (int i = 0; i < mesh.triangles_size(); ++i) {
    if (static_cast<int64_t>(mesh.triangles(i)) >= nv) {
      return Invalid(absl::StrCat(triangles, "[", i, "]"),
                     absl::StrCat("index ", mesh.triangles(i), " >= vertex count ", nv));
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateObject(const v1::ObjectModel& object) {
  RETURN_IF_ERROR(CheckNoUnknownFields(object, "object"));
  RETURN_IF_ERROR(CheckText(object.category(), "object.category", kMaxCategoryChars));
  RETURN_IF_ERROR(CheckText(object.id(), "object.id", kMaxRequestIdChars));
  RETURN_IF_ERROR(ValidateMesh(object.mesh(), "object.mesh"));
  RETURN_IF_ERROR(ValidatePointCloud(object.points(), "object.points", /*required=*/false));
  // Size before position: a mesh in millimetres fails here with the unit named.
  RETURN_IF_ERROR(convert::CheckObjectExtent(object.mesh().vertices(), "object.mesh.vertices"));
  RETURN_IF_ERROR(convert::CheckObjectExtent(object.points().xyz(), "object.points.xyz"));
  RETURN_IF_ERROR(
      convert::CheckObjectCoordinates(object.mesh().vertices(), "object.mesh.vertices"));
  RETURN_IF_ERROR(convert::CheckObjectCoordinates(object.points().xyz(), "object.points.xyz"));
  const int n = object.points().xyz_size() / 3;
  if (object.point_labels_size() != 0) {
    if (object.point_labels_size() != n) {
      return Invalid("object.point_labels",
                     absl::StrCat(object.point_labels_size(), " labels for ", n, " points"));
    }
    for (int i = 0; i < n; ++i) {
      const int label = object.point_labels(i);
      if (label < 0 || label >= object.part_names_size()) {
        return Invalid(
            absl::StrCat("object.point_labels[", i, "]"),
            absl::StrCat("label ", label, " outside part_names (", object.part_names_size(), ")"));
      }
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateSteering(const v1::SteeringConfig& s) {
  RETURN_IF_ERROR(CheckNoUnknownFields(s, "steering"));
  if (s.num_particles() < 0 || s.num_particles() > kMaxParticles) {
    return Invalid("steering.num_particles",
                   absl::StrCat(s.num_particles(), " outside [0, ", kMaxParticles, "]"));
  }
  if (s.num_steps() < 0 || s.num_steps() > kMaxSteps) {
    return Invalid("steering.num_steps",
                   absl::StrCat(s.num_steps(), " outside [0, ", kMaxSteps, "]"));
  }
  const float values[] = {s.guidance_weight(), s.gate_m(),  s.lambda(),  s.churn_eta(),
                          s.tau_m(),           s.delta_m(), s.margin_m()};
  const char* names[] = {"guidance_weight", "gate_m",  "lambda",  "churn_eta",
                         "tau_m",           "delta_m", "margin_m"};
  for (int i = 0; i < 7; ++i) {
    if (!std::isfinite(values[i]) || values[i] < 0) {
      return Invalid(absl::StrCat("steering.", names[i]),
                     absl::StrCat(values[i], " must be finite and >= 0"));
    }
  }
  const v1::RefineConfig& r = s.refine();
  RETURN_IF_ERROR(CheckNoUnknownFields(r, "steering.refine"));
  if (!v1::RefineMode_IsValid(r.mode())) {
    return Invalid("steering.refine.mode", absl::StrCat("unknown value ", r.mode()));
  }
  if (r.steps() < 0 || r.steps() > refine::kMaxSteps) {
    return Invalid("steering.refine.steps",
                   absl::StrCat(r.steps(), " outside [0, ", refine::kMaxSteps, "]"));
  }
  if (r.top_k() < 0 || r.top_k() > refine::kMaxTopK) {
    return Invalid("steering.refine.top_k",
                   absl::StrCat(r.top_k(), " outside [0, ", refine::kMaxTopK, "]"));
  }
  if (!std::isfinite(r.penetration_tolerance_m()) || r.penetration_tolerance_m() < 0) {
    return Invalid("steering.refine.penetration_tolerance_m",
                   absl::StrCat(r.penetration_tolerance_m(), " must be finite and >= 0"));
  }
  return absl::OkStatus();
}

absl::Status ValidateHandPose(const v1::HandPose& pose, const char* field) {
  const struct {
    const google::protobuf::RepeatedField<float>* values;
    const char* name;
    int expected;
  } parts[] = {{&pose.translation(), "translation", 3},
               {&pose.axis_angle(), "axis_angle", 3},
               {&pose.joints(), "joints", 22}};
  for (const auto& p : parts) {
    const std::string name = absl::StrCat(field, ".", p.name);
    if (p.values->size() != p.expected) {
      return Invalid(name,
                     absl::StrCat("expected ", p.expected, " values, got ", p.values->size()));
    }
    RETURN_IF_ERROR(CheckFinite(*p.values, name));
  }
  return absl::OkStatus();
}

absl::Status ValidateGraspRequest(const v1::GraspRequest& request) {
  RETURN_IF_ERROR(CheckNoUnknownFields(request, "request"));
  RETURN_IF_ERROR(CheckText(request.request_id(), "request_id", kMaxRequestIdChars));
  if (request.instruction().empty()) return Invalid("instruction", "empty");
  RETURN_IF_ERROR(CheckText(request.instruction(), "instruction", kMaxInstructionChars));
  bool blank = true;
  for (char c : request.instruction()) blank = blank && (c == ' ' || c == '\t');
  if (blank) return Invalid("instruction", "only whitespace");
  RETURN_IF_ERROR(ValidateObject(request.object()));
  if (request.object().category().empty()) return Invalid("object.category", "empty");
  RETURN_IF_ERROR(ValidateSteering(request.steering()));
  if (request.physics_checked_selection() && !request.validate()) {
    return Invalid("physics_checked_selection", "needs validate = true");
  }
  if (request.return_lookahead()) {
    // The sampler's N and S for this request (zero takes the default; single runs one particle).
    const v1::SteeringConfig& s = request.steering();
    const steering::SteeringConfig defaults;
    const int n = s.mode() == v1::STEERING_MODE_SINGLE ? 1
                  : s.num_particles() > 0              ? s.num_particles()
                                                       : defaults.num_particles;
    const int steps = s.num_steps() > 0 ? s.num_steps() : defaults.num_steps;
    RETURN_IF_ERROR(convert::CheckLookaheadSize(n, steps, "return_lookahead"));
  }
  if (!v1::ForbiddenRegion_IsValid(request.forbidden_region())) {
    return Invalid("forbidden_region", absl::StrCat("unknown value ", request.forbidden_region()));
  }
  const std::string& backend = request.parser_backend();
  if (!backend.empty() && backend != "rules" && backend != "llm") {
    return Invalid("parser_backend", absl::StrCat("'", backend, "' is not one of '', rules, llm"));
  }
  const std::string& grounding = request.grounding_backend();
  if (!grounding.empty() && grounding != "learned" && grounding != "labels" &&
      grounding != "torchscript") {
    return Invalid("grounding_backend", absl::StrCat("'", grounding,
                                                     "' is not one of '', learned, labels, "
                                                     "torchscript"));
  }
  if (grounding == "labels" && request.object().point_labels_size() == 0) {
    return Invalid("grounding_backend", "'labels' needs object.point_labels");
  }
  return absl::OkStatus();
}

}  // namespace negrasp::gateway
