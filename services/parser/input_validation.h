#pragma once
// Input checks at the parser's edge (issue: safety). The instruction is data, never commands:
// these checks only bound its size and reject control characters so that nothing the caller
// sends can break the prompt's framing or the log line; the content itself is never trusted.
//
//   RETURN_IF_ERROR(ValidateParseInput(request.category(), request.instruction()));
//
// Every error is INVALID_ARGUMENT and its message starts with the field's name.

#include <string_view>

#include "absl/status/status.h"
#include "proto/request_limits.h"

namespace negrasp::parser {

inline constexpr int kMaxInstructionChars = v1::kMaxInstructionChars;
inline constexpr int kMaxCategoryChars = v1::kMaxCategoryChars;

// Checks one text field: valid UTF-8, no C0/C1 control characters or DEL, not blank, at most
// `max_chars` code points. `field` names it in the message ("instruction: ...").
absl::Status ValidateTextField(std::string_view field, std::string_view value, int max_chars);

// Both fields of a Parse request, plus the backend preference ("", "rules" or "llm").
absl::Status ValidateParseInput(std::string_view category, std::string_view instruction,
                                std::string_view backend = "");

}  // namespace negrasp::parser
