#pragma once
// Enum-valued command-line flags read from the proto's own enum descriptor, so the accepted
// names are the contract's names and a typo is an error instead of a silent default.
//
//   ASSIGN_OR_RETURN(int mode, ParseEnumFlag("mode", "cfg", v1::SteeringMode_descriptor(),
//                                            "STEERING_MODE_"));   // STEERING_MODE_CFG
//
// A value is the enum value's name without `prefix`, in lower case ("full", "bon"); values
// ending in _UNSPECIFIED are not accepted (the flag's default stands for them).

#include <initializer_list>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "google/protobuf/descriptor.h"

namespace negrasp::cli {

// INVALID_ARGUMENT naming the flag and every accepted value, e.g.
// "--mode: unknown value 'fulll' (expected one of: full, bon, cfg, smc, single)".
absl::StatusOr<int> ParseEnumFlag(absl::string_view flag, absl::string_view value,
                                  const google::protobuf::EnumDescriptor* descriptor,
                                  absl::string_view prefix);

// INVALID_ARGUMENT unless `value` is one of `accepted` (for string flags with a fixed set).
absl::Status CheckChoiceFlag(absl::string_view flag, absl::string_view value,
                             std::initializer_list<absl::string_view> accepted);

}  // namespace negrasp::cli
