#include "services/physics/physics_service.h"

#include <prometheus/counter.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <utility>

#include "absl/strings/str_cat.h"
#include "common/convert/message_checks.h"
#include "common/rpc/status_convert.h"
#include "common/status/field_error.h"
#include "common/status/status_macros.h"

namespace negrasp::physics_service {
namespace {

absl::Status CheckLength(int size, int want, size_t pose, const char* field) {
  if (size != want) {
    return status::InvalidFieldError(
        absl::StrCat("poses[", pose, "].", field),
        absl::StrCat("poses[", pose, "].", field, " must have ", want, " values, got ", size));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<ValidateInputs> InputsFromProto(const v1::ValidateRequest& request) {
  ValidateInputs in;
  const v1::Mesh& mesh = request.object().mesh();
  if (mesh.vertices_size() % 3 != 0) {
    return status::InvalidFieldError(
        "object.mesh.vertices", absl::StrCat("object.mesh.vertices must hold x, y, z triples, got ",
                                             mesh.vertices_size(), " values"));
  }
  if (mesh.triangles_size() % 3 != 0) {
    return status::InvalidFieldError(
        "object.mesh.triangles", absl::StrCat("object.mesh.triangles must hold index triples, got ",
                                              mesh.triangles_size(), " values"));
  }
  // Checked before converting: a huge batch is refused without touching it.
  if (request.poses_size() > physics::kMaxPosesPerCall) {
    return status::InvalidFieldError(
        "poses", absl::StrCat("poses has ", request.poses_size(), " entries; at most ",
                              physics::kMaxPosesPerCall, " per call"));
  }
  RETURN_IF_ERROR(convert::CheckObjectCoordinates(mesh.vertices(), "object.mesh.vertices"));
  in.mesh.vertices.reserve(mesh.vertices_size() / 3);
  for (int i = 0; i + 2 < mesh.vertices_size(); i += 3) {
    in.mesh.vertices.emplace_back(mesh.vertices(i), mesh.vertices(i + 1), mesh.vertices(i + 2));
  }
  in.mesh.triangles.reserve(mesh.triangles_size() / 3);
  for (int i = 0; i + 2 < mesh.triangles_size(); i += 3) {
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      const uint32_t index = mesh.triangles(i + k);
      // Indices past INT_MAX map to -1: reported out of range by the library's
      // mesh check.
      t[k] = index > static_cast<uint32_t>(INT32_MAX) ? -1 : static_cast<int>(index);
    }
    in.mesh.triangles.push_back(t);
  }
  for (int p = 0; p < request.poses_size(); ++p) {
    const v1::HandPose& pose = request.poses(p);
    RETURN_IF_ERROR(CheckLength(pose.translation_size(), 3, p, "translation"));
    RETURN_IF_ERROR(CheckLength(pose.axis_angle_size(), 3, p, "axis_angle"));
    RETURN_IF_ERROR(CheckLength(pose.joints_size(), 22, p, "joints"));
    physics::GraspPose g;
    for (int k = 0; k < 3; ++k) g[k] = pose.translation(k);
    for (int k = 0; k < 3; ++k) g[3 + k] = pose.axis_angle(k);
    for (int k = 0; k < 22; ++k) g[6 + k] = pose.joints(k);
    in.clamped_joints.push_back(request.clamp_to_limits() ? physics::ClampToJointLimits(&g)
                                                          : std::vector<int>{});
    // Values are checked per pose: one bad pose of a batch fails only itself.
    in.pose_status.push_back(physics::CheckPose(g, p));
    in.poses.push_back(g);
  }
  // SimConfig: zero keeps the default (physics.proto).
  const v1::SimConfig& c = request.config();
  switch (c.criterion()) {
    case v1::STABILITY_CRITERION_UNSPECIFIED:
    case v1::STABILITY_CRITERION_CONTACT:
      in.config.criterion = physics::StabilityCriterion::kContact;
      break;
    case v1::STABILITY_CRITERION_DISPLACEMENT:
      in.config.criterion = physics::StabilityCriterion::kDisplacement;
      break;
    default:
      return status::InvalidFieldError(
          "config.criterion",
          absl::StrCat("config.criterion has unknown value ", static_cast<int>(c.criterion())));
  }
  if (c.friction() != 0) in.config.friction = c.friction();
  if (c.object_density_kg_m3() != 0) in.config.object_density_kg_m3 = c.object_density_kg_m3();
  if (c.steps() != 0) in.config.steps = c.steps();
  if (c.time_step_s() != 0) in.config.time_step_s = c.time_step_s();
  if (c.displacement_threshold_m() != 0) {
    in.config.displacement_threshold_m = c.displacement_threshold_m();
  }
  if (c.penetration_threshold_m() != 0) {
    in.config.penetration_threshold_m = c.penetration_threshold_m();
  }
  return in;
}

void ResultToProto(const physics::PoseResult& r, v1::PoseResult* out) {
  out->set_stable(r.stable);
  out->set_max_penetration_m(static_cast<float>(r.max_penetration_m));
  out->set_reason(r.reason);
  out->set_sim_time_s(r.sim_time_s);
  for (const physics::DirectionResult& d : r.directions) {
    v1::DirectionResult* dr = out->add_directions();
    for (int k = 0; k < 3; ++k) dr->add_gravity(static_cast<float>(d.gravity[k]));
    dr->set_displacement_m(static_cast<float>(d.displacement_m));
    dr->set_rotation_rad(static_cast<float>(d.rotation_rad));
    dr->set_contact_count(d.contact_count);
    dr->set_held(d.held);
  }
}

PhysicsService::PhysicsService(rpc::ServiceHost* host,
                               std::unique_ptr<physics::PhysicsValidator> validator)
    : host_(host), validator_(std::move(validator)) {
  prometheus::Registry& registry = host->metrics();
  poses_validated_ = &prometheus::BuildCounter()
                          .Name("negrasp_physics_poses_validated_total")
                          .Help("Poses simulated under the six gravity directions")
                          .Register(registry)
                          .Add({});
  stable_poses_ = &prometheus::BuildCounter()
                       .Name("negrasp_physics_stable_poses_total")
                       .Help("Validated poses found stable")
                       .Register(registry)
                       .Add({});
  stable_share_ = &prometheus::BuildGauge()
                       .Name("negrasp_physics_stable_share")
                       .Help("Share of validated poses found stable since start")
                       .Register(registry)
                       .Add({});
  simulation_seconds_ =
      &prometheus::BuildHistogram()
           .Name("negrasp_physics_simulation_seconds")
           .Help("Worker seconds spent simulating one pose (six directions)")
           .Register(registry)
           .Add({}, prometheus::Histogram::BucketBoundaries{0.001, 0.002, 0.005, 0.01, 0.02, 0.05,
                                                            0.1, 0.2, 0.5, 1.0, 2.0});
  nonfinite_results_ = &prometheus::BuildCounter()
                            .Name("negrasp_physics_nonfinite_results_total")
                            .Help(
                                "Simulated poses whose result held a NaN or infinity "
                                "(answered with PoseResult.code INTERNAL)")
                            .Register(registry)
                            .Add({});
}

grpc::Status PhysicsService::Validate(grpc::ServerContext* context,
                                      const v1::ValidateRequest* request,
                                      v1::ValidateResponse* response) {
  rpc::ServiceHost::Ticket ticket;
  if (absl::Status s = host_->Admit(context, &ticket); !s.ok()) return rpc::ToGrpcStatus(s);
  absl::StatusOr<ValidateInputs> in = InputsFromProto(*request);
  if (!in.ok()) return rpc::ToGrpcStatus(in.status());
  if (context->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "cancelled");
  // Whole-request checks first: with every pose refused the validator is never called.
  if (absl::Status s = physics::CheckConfig(in->config); !s.ok()) return rpc::ToGrpcStatus(s);
  if (absl::Status s = physics::CheckMesh(in->mesh); !s.ok()) return rpc::ToGrpcStatus(s);
  std::vector<physics::GraspPose> runnable;
  for (size_t p = 0; p < in->poses.size(); ++p) {
    if (in->pose_status[p].ok()) runnable.push_back(in->poses[p]);
  }
  std::vector<physics::PoseResult> results;
  if (!runnable.empty()) {
    absl::StatusOr<std::vector<physics::PoseResult>> simulated =
        validator_->Validate(in->mesh, runnable, in->config);
    if (!simulated.ok()) return rpc::ToGrpcStatus(simulated.status());
    results = std::move(*simulated);
  }
  int stable = 0;
  size_t next = 0;
  for (size_t p = 0; p < in->poses.size(); ++p) {
    v1::PoseResult* out = response->add_results();
    if (!in->pose_status[p].ok()) {
      out->set_code(static_cast<int>(in->pose_status[p].code()));
      out->set_error(std::string(in->pose_status[p].message()));
      continue;
    }
    const physics::PoseResult& r = results[next++];
    ResultToProto(r, out);
    for (int j : in->clamped_joints[p]) out->add_clamped_joints(j);
    // A diverged simulation must not leak NaN: this pose becomes INTERNAL, the others stand.
    if (absl::Status finite = convert::CheckFinite(*out, absl::StrCat("poses[", p, "]"));
        !finite.ok()) {
      nonfinite_results_->Increment();
      out->Clear();
      out->set_code(static_cast<int>(absl::StatusCode::kInternal));
      out->set_error(
          absl::StrCat("physics: ", convert::kNonFiniteResult, " (", finite.message(), ")"));
      continue;
    }
    simulation_seconds_->Observe(r.sim_time_s);
    stable += r.stable;
  }
  {
    absl::MutexLock lock(&share_mutex_);
    poses_validated_->Increment(static_cast<double>(results.size()));
    stable_poses_->Increment(stable);
    if (poses_validated_->Value() > 0) {
      stable_share_->Set(stable_poses_->Value() / poses_validated_->Value());
    }
  }
  return grpc::Status::OK;
}

}  // namespace negrasp::physics_service
