#include "tools/eval/eval_candidates.h"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "common/rpc/status_convert.h"

namespace negrasp::eval {

absl::StatusOr<nlohmann::json> ValidateCandidates(v1::PhysicsValidator::StubInterface& physics,
                                                  const v1::ObjectModel& object,
                                                  const v1::GraspResponse& response,
                                                  double timeout_s) {
  const v1::SampleResponse& sample = response.sample();
  const auto& order = sample.diagnostics().candidate_order();
  if (order.empty() || sample.particles_size() == 0) {
    return absl::FailedPreconditionError(
        "no refined candidates in the response (refinement off, or particles not returned)");
  }
  v1::ValidateRequest request;
  *request.mutable_object() = object;
  for (int index : order) {
    if (index < 0 || index >= sample.particles_size()) {
      return absl::InternalError(
          absl::StrCat("candidate_order names particle ", index, " of ", sample.particles_size()));
    }
    *request.add_poses() = sample.particles(index).pose();
  }
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() +
                   std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000)));
  v1::ValidateResponse validated;
  if (grpc::Status s = physics.Validate(&ctx, request, &validated); !s.ok()) {
    return rpc::FromGrpcStatus(s);
  }
  if (validated.results_size() != order.size()) {
    return absl::InternalError(
        absl::StrCat("physics answered ", validated.results_size(), " poses of ", order.size()));
  }
  nlohmann::json candidates = nlohmann::json::array();
  for (int j = 0; j < order.size(); ++j) {
    const v1::Particle& p = sample.particles(order[j]);
    const v1::PoseResult& r = validated.results(j);
    const v1::GraspMeasures& after = p.refinement().after();
    candidates.push_back({{"particle", order[j]},
                          {"stable", r.code() == 0 && r.stable()},
                          {"reason", r.code() == 0 ? r.reason() : r.error()},
                          {"physics_penetration_mm", r.max_penetration_m() * 1e3},
                          {"penetration_mm", after.max_penetration_mm()},
                          {"forbidden_mm", after.forbidden_distance_mm()},
                          {"contact_links", after.contact_links()},
                          {"object_distance_mm", p.object_distance_m() * 1e3},
                          {"clearance_mm", p.clearance_m() * 1e3},
                          {"max_potential", p.max_potential()},
                          {"accepted", p.refinement().accepted()}});
  }
  return nlohmann::json{{"selected", sample.selected()}, {"candidates", std::move(candidates)}};
}

}  // namespace negrasp::eval
