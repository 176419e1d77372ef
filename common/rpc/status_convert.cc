#include "common/rpc/status_convert.h"

#include <string>

#include "absl/strings/cord.h"
#include "absl/strings/str_cat.h"
#include "common/status/field_error.h"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace negrasp::rpc {
namespace {

// What is wrong with `field`: the message after "<field>: " when it has that form, else all of
// it ("poses has 65 entries; at most 64 per call").
std::string Description(absl::string_view message, absl::string_view field) {
  const std::string head = absl::StrCat(field, ": ");
  const size_t at = message.find(head);
  return std::string(at == absl::string_view::npos ? message : message.substr(at + head.size()));
}

}  // namespace

grpc::Status ToGrpcStatus(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  const auto code = static_cast<grpc::StatusCode>(status.code());
  const std::string message(status.message());
  const std::string field = status::ViolatedField(status);
  if (field.empty()) return grpc::Status(code, message);
  google::rpc::BadRequest bad_request;
  google::rpc::BadRequest::FieldViolation* violation = bad_request.add_field_violations();
  violation->set_field(field);
  violation->set_description(Description(message, field));
  google::rpc::Status details;
  details.set_code(static_cast<int>(code));
  details.set_message(message);
  details.add_details()->PackFrom(bad_request);
  return grpc::Status(code, message, details.SerializeAsString());
}

absl::Status FromGrpcStatus(const grpc::Status& status) {
  if (status.ok()) return absl::OkStatus();
  absl::Status out(static_cast<absl::StatusCode>(status.error_code()), status.error_message());
  google::rpc::Status details;
  if (status.error_details().empty() || !details.ParseFromString(status.error_details())) {
    return out;
  }
  for (const google::protobuf::Any& any : details.details()) {
    google::rpc::BadRequest bad_request;
    if (any.UnpackTo(&bad_request) && bad_request.field_violations_size() > 0) {
      out.SetPayload(status::kFieldPayloadUrl, absl::Cord(bad_request.field_violations(0).field()));
      break;
    }
  }
  return out;
}

absl::Status Annotate(const absl::Status& status, absl::string_view stage) {
  if (status.ok()) return status;
  absl::Status out(status.code(), absl::StrCat(stage, ": ", status.message()));
  status.ForEachPayload(
      [&out](absl::string_view url, const absl::Cord& payload) { out.SetPayload(url, payload); });
  return out;
}

}  // namespace negrasp::rpc
