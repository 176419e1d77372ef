#pragma once
// GroundingService: negrasp.v1.PartGrounding.Ground over a GrounderSet (common/grounding): one
// label per point from the request's closed vocabulary, a confidence per point and the forbidden
// region F (paper Sec. 3.2). The request's `backend` picks "learned", "labels" or "torchscript";
// "" picks "labels" when the object carries its own labels, else the server default.
//
// Errors: INVALID_ARGUMENT naming the field for malformed or oversized input (points, vocabulary,
// names, forbidden names, object labels, backend); FAILED_PRECONDITION when the chosen backend
// is not available on this server (with the reason it failed to load). An empty region is OK
// with empty_reason set.
//
// Thread safety: Ground may run concurrently; the GrounderSet must outlive the service.

#include "absl/status/status.h"
#include "common/grounding/grounder.h"
#include "negrasp/v1/grounding.grpc.pb.h"

namespace prometheus {
class Registry;
template <typename T>
class Family;
class Counter;
}  // namespace prometheus
namespace negrasp::rpc {
class ServiceHost;
}

namespace negrasp::grounding {

// Request -> GroundingInput; INVALID_ARGUMENT for a packed xyz not a multiple of 3 or over the
// point limit (checked before copying).
absl::StatusOr<GroundingInput> InputFromProto(const v1::GroundRequest& request);

class GroundingService final : public v1::PartGrounding::Service {
 public:
  // `host` and `registry` may be null (tests without a server).
  GroundingService(const GrounderSet* grounders, rpc::ServiceHost* host,
                   prometheus::Registry* registry);

  grpc::Status Ground(grpc::ServerContext* context, const v1::GroundRequest* request,
                      v1::GroundResponse* response) override;

  // The call without gRPC.
  absl::Status Run(const v1::GroundRequest& request, v1::GroundResponse* response) const;

 private:
  const GrounderSet* grounders_;
  rpc::ServiceHost* host_;
  prometheus::Family<prometheus::Counter>* calls_ = nullptr;
};

}  // namespace negrasp::grounding
