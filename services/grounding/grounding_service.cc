#include "services/grounding/grounding_service.h"

#include <grpcpp/grpcpp.h>
#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/registry.h>

#include "absl/strings/str_cat.h"
#include "common/rpc/server.h"
#include "common/rpc/status_convert.h"
#include "common/status/field_error.h"

namespace negrasp::grounding {

absl::StatusOr<GroundingInput> InputFromProto(const v1::GroundRequest& request) {
  const int coords = request.points().xyz_size();
  if (coords % 3 != 0) {
    return status::InvalidField("points.xyz",
                                absl::StrCat(coords, " values is not a multiple of 3"));
  }
  if (coords / 3 > kMaxPoints) {
    return status::InvalidField(
        "points", absl::StrCat(coords / 3, " points exceed the limit of ", kMaxPoints));
  }
  GroundingInput in;
  in.points.reserve(coords / 3);
  for (int i = 0; i < coords; i += 3) {
    in.points.emplace_back(request.points().xyz(i), request.points().xyz(i + 1),
                           request.points().xyz(i + 2));
  }
  in.vocabulary.assign(request.vocabulary().begin(), request.vocabulary().end());
  in.forbidden.assign(request.forbidden().begin(), request.forbidden().end());
  in.category = request.category();
  in.object_point_labels.assign(request.object_point_labels().begin(),
                                request.object_point_labels().end());
  in.object_part_names.assign(request.object_part_names().begin(),
                              request.object_part_names().end());
  return in;
}

GroundingService::GroundingService(const GrounderSet* grounders, rpc::ServiceHost* host,
                                   prometheus::Registry* registry)
    : grounders_(grounders), host_(host) {
  if (registry != nullptr) {
    calls_ = &prometheus::BuildCounter()
                  .Name("negrasp_grounding_calls_total")
                  .Help("Ground calls answered, by backend and whether F came back empty")
                  .Register(*registry);
  }
}

absl::Status GroundingService::Run(const v1::GroundRequest& request,
                                   v1::GroundResponse* response) const {
  absl::StatusOr<GroundingInput> input = InputFromProto(request);
  if (!input.ok()) return input.status();
  absl::StatusOr<GroundingResult> result = grounders_->Ground(*input, request.backend());
  if (!result.ok()) return result.status();
  response->mutable_labels()->Assign(result->labels.begin(), result->labels.end());
  response->mutable_confidence()->Assign(result->confidence.begin(), result->confidence.end());
  response->mutable_forbidden_indices()->Assign(result->forbidden_indices.begin(),
                                                result->forbidden_indices.end());
  response->set_backend(result->backend);
  response->set_empty_reason(result->empty_reason);
  if (calls_ != nullptr) {
    calls_
        ->Add({{"backend", result->backend},
               {"empty_region", result->forbidden_indices.empty() ? "true" : "false"}})
        .Increment();
  }
  return absl::OkStatus();
}

grpc::Status GroundingService::Ground(grpc::ServerContext* context,
                                      const v1::GroundRequest* request,
                                      v1::GroundResponse* response) {
  rpc::ServiceHost::Ticket ticket;
  if (host_ != nullptr) {
    absl::Status admitted = host_->Admit(context, &ticket);
    if (!admitted.ok()) return rpc::ToGrpcStatus(admitted);
  }
  absl::Status status = Run(*request, response);
  if (!status.ok()) {
    return rpc::ToGrpcStatus(
        absl::Status(status.code(), absl::StrCat("grounding: ", status.message())));
  }
  return grpc::Status::OK;
}

}  // namespace negrasp::grounding
