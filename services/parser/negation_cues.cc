#include "services/parser/negation_cues.h"

#include <vector>

#include "common/text/negation_vocabulary.h"
#include "common/text/text.h"

namespace negrasp::parser {
namespace {

// Lower-cased words: the typographic apostrophe becomes ', everything that is not a letter,
// digit, apostrophe or non-ASCII byte separates words, and "dont" is read as "don't".
std::vector<std::string> LowerWords(std::string_view text) {
  std::vector<std::string> words =
      text::LowerWords(text::FoldTypographicApostrophes(text, /*left_too=*/false),
                       {text::Apostrophes::kKeep, /*non_ascii=*/true});
  for (std::string& w : words) w = text::FoldContraction(w);
  return words;
}

}  // namespace

std::string FindNegationCue(std::string_view text) {
  return text::FirstNegationCue(LowerWords(text));
}

}  // namespace negrasp::parser
