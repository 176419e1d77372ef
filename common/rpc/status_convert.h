#pragma once
// absl::Status <-> grpc::Status, in one place. The codes match numerically (Abseil's design).

#include <grpcpp/support/status.h>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace negrasp::rpc {

grpc::Status ToGrpcStatus(const absl::Status& status);
absl::Status FromGrpcStatus(const grpc::Status& status);
// Prefixes the message with "<stage>: " keeping the code (a failing stage names itself).
absl::Status Annotate(const absl::Status& status, absl::string_view stage);

}  // namespace negrasp::rpc
