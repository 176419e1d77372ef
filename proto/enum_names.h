#pragma once
// The text of the gateway's enums in logs, metrics labels, error messages and the CLI summary:
// the value's name without its prefix, lower case for stages ("parse") and physics states
// ("validated"), upper case for stage codes ("OK", "SKIPPED"), so that text reads as the strings
// these enums replaced. UNSPECIFIED reads as "".

#include <string>

#include "absl/status/status.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "negrasp/v1/gateway.pb.h"

namespace negrasp::v1 {
namespace enum_names_internal {

inline std::string Suffix(const std::string& name, const char* prefix) {
  if (absl::EndsWith(name, "_UNSPECIFIED") || !absl::StartsWith(name, prefix)) return "";
  return name.substr(std::string(prefix).size());
}

}  // namespace enum_names_internal

inline std::string StageName(Stage stage) {
  return absl::AsciiStrToLower(enum_names_internal::Suffix(Stage_Name(stage), "STAGE_"));
}

inline std::string StageCodeName(StageCode code) {
  return enum_names_internal::Suffix(StageCode_Name(code), "STAGE_CODE_");
}

inline std::string PhysicsStateName(PhysicsState state) {
  return absl::AsciiStrToLower(
      enum_names_internal::Suffix(PhysicsState_Name(state), "PHYSICS_STATE_"));
}

// A stage's code from its call's status: google.rpc.Code + 1 (gateway.proto, StageCode).
inline StageCode StageCodeOf(absl::StatusCode code) {
  return static_cast<StageCode>(static_cast<int>(code) + 1);
}

}  // namespace negrasp::v1
