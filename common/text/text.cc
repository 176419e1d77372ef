#include "common/text/text.h"

#include <cctype>
#include <cstdio>

namespace negrasp::text {

std::string FoldTypographicApostrophes(std::string_view text, bool left_too) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    // U+2019 is E2 80 99 in UTF-8, U+2018 is E2 80 98.
    if (static_cast<unsigned char>(text[i]) == 0xE2 && i + 2 < text.size() &&
        static_cast<unsigned char>(text[i + 1]) == 0x80 &&
        (static_cast<unsigned char>(text[i + 2]) == 0x99 ||
         (left_too && static_cast<unsigned char>(text[i + 2]) == 0x98))) {
      out.push_back('\'');
      i += 2;
    } else {
      out.push_back(text[i]);
    }
  }
  return out;
}

std::vector<std::string> LowerWords(std::string_view text, WordOptions options) {
  std::vector<std::string> words;
  std::string cur;
  const auto flush = [&]() {
    if (options.apostrophes == Apostrophes::kInner) {
      while (!cur.empty() && cur.back() == '\'') cur.pop_back();
    }
    if (!cur.empty()) words.push_back(std::move(cur));
    cur.clear();
  };
  for (const char raw : text) {
    const unsigned char c = static_cast<unsigned char>(raw);
    const bool word_char =
        std::isalnum(c) || (options.non_ascii && c >= 0x80) ||
        (raw == '\'' && (options.apostrophes == Apostrophes::kKeep ||
                         (options.apostrophes == Apostrophes::kInner && !cur.empty())));
    if (word_char) {
      cur.push_back(static_cast<char>(std::tolower(c)));
    } else {
      flush();
    }
  }
  flush();
  return words;
}

std::string HashHex(uint64_t hash) {
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  return std::string(hex);
}

}  // namespace negrasp::text
