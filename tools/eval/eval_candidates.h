#pragma once
// How well the final selection's order predicts physics: every refined candidate of a response
// validated, with the measures the selection saw. For choosing selection rules on the train
// split (docs/results/selection-order/); the reported tables never use it.
//
//   v1::GraspRequest r = ...; r.set_return_all_particles(true);
//   ASSIGN_OR_RETURN(nlohmann::json row, eval::ValidateCandidates(*physics, object, response));
//
// Thread safety: stateless; the stub is used as gRPC stubs allow (concurrently).

#include "absl/status/statusor.h"
#include "negrasp/v1/gateway.pb.h"
#include "negrasp/v1/physics.grpc.pb.h"
#include "nlohmann/json.hpp"

namespace negrasp::eval {

// One JSON object: "selected" (particle index), "candidates": per refined candidate in the
// selection's order {particle, stable, reason, physics_penetration_mm, penetration_mm,
// forbidden_mm, contact_links, object_distance_mm, clearance_mm, max_potential, accepted}.
// FailedPrecondition when the response has no refined candidates (refinement off, or the
// particles were not returned); the physics call's status otherwise.
absl::StatusOr<nlohmann::json> ValidateCandidates(v1::PhysicsValidator::StubInterface& physics,
                                                  const v1::ObjectModel& object,
                                                  const v1::GraspResponse& response,
                                                  double timeout_s);

}  // namespace negrasp::eval
