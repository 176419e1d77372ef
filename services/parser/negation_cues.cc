#include "services/parser/negation_cues.h"

#include <cctype>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_split.h"

namespace negrasp::parser {
namespace {

// Lower-cases, maps the typographic apostrophe to ' and turns everything that is not a letter,
// digit or apostrophe into a single space, with a space on both ends.
std::string WordString(std::string_view text) {
  std::string out = " ";
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == 0xE2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80 &&
        static_cast<unsigned char>(text[i + 2]) == 0x99) {
      out.push_back('\'');
      i += 2;
    } else if (std::isalnum(c) || c == '\'' || c >= 0x80) {
      out.push_back(static_cast<char>(std::tolower(c)));
    } else if (out.back() != ' ') {
      out.push_back(' ');
    }
  }
  if (out.back() != ' ') out.push_back(' ');
  return out;
}

}  // namespace

std::string FindNegationCue(std::string_view text) {
  static const std::vector<std::string>* const kPhrases = new std::vector<std::string>{
      // The paper's list (Appendix "Datasets").
      "avoid", "not", "never", "without", "do not", "don't", "except", "refrain", "away from",
      // The parser's other expressions.
      "avoiding", "avoids", "clear of", "other than", "rather than", "instead of", "anything but",
      "anywhere but", "everything but", "off limits", "untouched", "no contact", "neither",
      "forbidden", "prohibited", "excluding", "mustn't", "cannot", "dont", "keep off",
      "keep your fingers off", "keep your hand off", "hands off", "fingers off", "stay off"};
  const std::string words = WordString(text);
  for (const std::string& phrase : *kPhrases) {
    if (absl::StrContains(words, " " + phrase + " ")) return phrase;
  }
  // Any contraction of not: don't, can't, shouldn't, won't, ...
  for (absl::string_view w : absl::StrSplit(words, ' ', absl::SkipEmpty())) {
    if (absl::EndsWith(w, "n't")) return std::string(w);
  }
  // "leave ... alone" is split around the part.
  if (absl::StrContains(words, " leave ") && absl::StrContains(words, " alone ")) {
    return "leave ... alone";
  }
  return "";
}

}  // namespace negrasp::parser
