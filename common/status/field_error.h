#pragma once
// INVALID_ARGUMENT that names a request field, for the caller's error details. The message is
// unchanged (it names the field in words, "steering.num_particles: must be at most 256"); the
// field path travels beside it as a payload, which common/rpc's ToGrpcStatus sends as a
// google.rpc.BadRequest field violation in the grpc-status-details-bin trailer and
// FromGrpcStatus reads back (docs/reference.md, Serving).

#include <string>

#include "absl/status/status.h"
#include "absl/strings/cord.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace negrasp::status {

// The payload's type URL: a field path in a request, e.g. "poses[1].joints".
inline constexpr absl::string_view kFieldPayloadUrl = "negrasp.dev/request-field";

// INVALID_ARGUMENT with `message`, which names `field`.
inline absl::Status InvalidFieldError(absl::string_view field, absl::string_view message) {
  absl::Status status = absl::InvalidArgumentError(message);
  status.SetPayload(kFieldPayloadUrl, absl::Cord(field));
  return status;
}

// The usual form: "<field>: <what>".
inline absl::Status InvalidField(absl::string_view field, absl::string_view what) {
  return InvalidFieldError(field, absl::StrCat(field, ": ", what));
}

// The field an InvalidFieldError names, or "" for any other status.
inline std::string ViolatedField(const absl::Status& status) {
  // absl::optional: Debian's Abseil does not alias it to std::optional.
  const auto field = status.GetPayload(kFieldPayloadUrl);
  return field.has_value() ? std::string(*field) : std::string();
}

}  // namespace negrasp::status
