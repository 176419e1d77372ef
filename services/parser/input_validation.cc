#include "services/parser/input_validation.h"

#include <cstdint>
#include <string>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "common/status/field_error.h"

namespace negrasp::parser {
namespace {

// Decodes one UTF-8 code point at `i`; returns its length, 0 when malformed.
int DecodeUtf8(std::string_view s, size_t i, uint32_t* cp) {
  const auto b = [&](size_t k) { return static_cast<uint8_t>(s[k]); };
  const uint8_t c = b(i);
  int len = 0;
  uint32_t v = 0;
  if (c < 0x80) {
    *cp = c;
    return 1;
  } else if ((c & 0xE0) == 0xC0) {
    len = 2;
    v = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    len = 3;
    v = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    len = 4;
    v = c & 0x07;
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  for (int k = 1; k < len; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    v = (v << 6) | (b(i + k) & 0x3F);
  }
  // Overlong forms and surrogates are malformed.
  if ((len == 2 && v < 0x80) || (len == 3 && v < 0x800) || (len == 4 && v < 0x10000) ||
      (v >= 0xD800 && v <= 0xDFFF) || v > 0x10FFFF) {
    return 0;
  }
  *cp = v;
  return len;
}

}  // namespace

absl::Status ValidateTextField(std::string_view field_name, std::string_view value, int max_chars) {
  const std::string field(field_name);
  int chars = 0;
  bool blank = true;
  for (size_t i = 0; i < value.size();) {
    uint32_t cp = 0;
    const int len = DecodeUtf8(value, i, &cp);
    if (len == 0) {
      return status::InvalidField(field, absl::StrCat("not valid UTF-8 at byte ", i));
    }
    if (cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp <= 0x9F)) {
      return status::InvalidField(
          field, absl::StrCat("control character U+",
                              absl::AsciiStrToUpper(absl::StrCat(absl::Hex(cp, absl::kZeroPad4))),
                              " at byte ", i));
    }
    if (cp != ' ') blank = false;
    ++chars;
    i += len;
  }
  if (blank) return status::InvalidField(field, "must not be empty");
  if (chars > max_chars) {
    return status::InvalidField(
        field, absl::StrCat("longer than ", max_chars, " characters (got ", chars, ")"));
  }
  return absl::OkStatus();
}

absl::Status ValidateParseInput(std::string_view category, std::string_view instruction,
                                std::string_view backend) {
  absl::Status s = ValidateTextField("category", category, kMaxCategoryChars);
  if (!s.ok()) return s;
  s = ValidateTextField("instruction", instruction, kMaxInstructionChars);
  if (!s.ok()) return s;
  if (!backend.empty() && backend != "rules" && backend != "llm") {
    return status::InvalidField(
        "backend",
        absl::StrCat("must be \"\", \"rules\" or \"llm\" (got \"", std::string(backend), "\")"));
  }
  return absl::OkStatus();
}

}  // namespace negrasp::parser
