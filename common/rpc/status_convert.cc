#include "common/rpc/status_convert.h"

#include <string>

namespace negrasp::rpc {

grpc::Status ToGrpcStatus(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  return grpc::Status(static_cast<grpc::StatusCode>(status.code()), std::string(status.message()));
}

absl::Status FromGrpcStatus(const grpc::Status& status) {
  if (status.ok()) return absl::OkStatus();
  return absl::Status(static_cast<absl::StatusCode>(status.error_code()), status.error_message());
}

absl::Status Annotate(const absl::Status& status, absl::string_view stage) {
  if (status.ok()) return status;
  return absl::Status(status.code(), std::string(stage) + ": " + std::string(status.message()));
}

}  // namespace negrasp::rpc
