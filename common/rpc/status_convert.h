#pragma once
// absl::Status <-> grpc::Status, in one place. The codes match numerically (Abseil's design).
// The field an INVALID_ARGUMENT names (common/status/field_error.h) crosses as a
// google.rpc.Status holding one google.rpc.BadRequest field violation, in the binary status
// details gRPC sends as the grpc-status-details-bin trailer (docs/reference.md, Serving); the
// message text is the same either way.

#include <grpcpp/support/status.h>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace negrasp::rpc {

grpc::Status ToGrpcStatus(const absl::Status& status);
absl::Status FromGrpcStatus(const grpc::Status& status);
// Prefixes the message with "<stage>: " keeping the code and the payloads, the named field
// included (a failing stage names itself).
absl::Status Annotate(const absl::Status& status, absl::string_view stage);

}  // namespace negrasp::rpc
