#include "services/parser/negation_cues.h"

#include <cctype>
#include <vector>

#include "absl/strings/str_split.h"
#include "common/instructions/negation_vocabulary.h"

namespace negrasp::parser {
namespace {

// Lower-cased words: the typographic apostrophe becomes ', everything that is not a letter,
// digit or apostrophe separates words, and "dont" is read as "don't".
std::vector<std::string> LowerWords(std::string_view text) {
  std::string flat;
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == 0xE2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80 &&
        static_cast<unsigned char>(text[i + 2]) == 0x99) {
      flat.push_back('\'');
      i += 2;
    } else if (std::isalnum(c) || c == '\'' || c >= 0x80) {
      flat.push_back(static_cast<char>(std::tolower(c)));
    } else {
      flat.push_back(' ');
    }
  }
  std::vector<std::string> words;
  for (absl::string_view w : absl::StrSplit(flat, ' ', absl::SkipEmpty())) {
    words.push_back(instructions::FoldContraction(std::string(w)));
  }
  return words;
}

}  // namespace

std::string FindNegationCue(std::string_view text) {
  return instructions::FirstNegationCue(LowerWords(text));
}

}  // namespace negrasp::parser
