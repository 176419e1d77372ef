#include "clients/cli/enum_flag.h"

#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace negrasp::cli {
namespace {

absl::Status Unknown(absl::string_view flag, absl::string_view value,
                     const std::vector<std::string>& accepted) {
  return absl::InvalidArgumentError(
      absl::StrCat("--", flag, ": unknown value '", value,
                   "' (expected one of: ", absl::StrJoin(accepted, ", "), ")"));
}

}  // namespace

absl::StatusOr<int> ParseEnumFlag(absl::string_view flag, absl::string_view value,
                                  const google::protobuf::EnumDescriptor* descriptor,
                                  absl::string_view prefix) {
  std::vector<std::string> accepted;
  for (int i = 0; i < descriptor->value_count(); ++i) {
    const std::string& name = descriptor->value(i)->name();
    if (!absl::StartsWith(name, prefix) || absl::EndsWith(name, "_UNSPECIFIED")) continue;
    const std::string short_name = absl::AsciiStrToLower(name.substr(prefix.size()));
    if (short_name == value) return descriptor->value(i)->number();
    accepted.push_back(short_name);
  }
  return Unknown(flag, value, accepted);
}

absl::Status CheckChoiceFlag(absl::string_view flag, absl::string_view value,
                             std::initializer_list<absl::string_view> accepted) {
  std::vector<std::string> names;
  for (absl::string_view a : accepted) {
    if (a == value) return absl::OkStatus();
    names.push_back(a.empty() ? "''" : std::string(a));
  }
  return Unknown(flag, value, names);
}

}  // namespace negrasp::cli
