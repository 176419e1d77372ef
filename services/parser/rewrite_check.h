#pragma once
// Test-only: is a rewrite a well-formed positive prompt A? (issue 17: no rewrite ends in a
// dangling verb or keeps a negation.)
//
//   RewriteProblem("Lift the kettle by the handle, and the spout should see.") == "ends in \"see\""
//   RewriteProblem("Lift the kettle by the handle.") == ""

#include <cctype>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "services/parser/negation_cues.h"

namespace negrasp::parser {

// The last word of a sentence that leaves it unfinished ("...and the spout should see."): a
// function word, an auxiliary, or a verb that needs an object. Verbs that double as part nouns
// ("by the grip", "the handle") are not listed; a one-word sentence ("Grip.") is caught apart.
inline bool DanglingEnd(const std::string& last_word) {
  static const std::set<std::string> kDangling = {
      "see",    "sees",  "be",    "been", "is",     "are",  "was",  "should", "must",
      "may",    "can",   "could", "will", "would",  "to",   "the",  "a",      "an",
      "its",    "their", "your",  "of",   "with",   "by",   "at",   "on",     "from",
      "and",    "or",    "but",   "so",   "make",   "sure", "let",  "keep",   "stay",
      "remain", "put",   "get",   "has",  "have",   "do",   "does", "any",    "every",
      "no",     "while", "as",    "than", "except", "it's", "not"};
  return kDangling.count(last_word) > 0;
}

// "" when `rewrite` is a well-formed positive prompt A, else what is wrong with it.
inline std::string RewriteProblem(const std::string& rewrite) {
  if (rewrite.empty()) return "empty";
  const std::string cue = FindNegationCue(rewrite);
  if (!cue.empty()) return "keeps the cue \"" + cue + "\"";
  for (absl::string_view sentence : absl::StrSplit(rewrite, absl::ByAnyChar(".!?;"))) {
    std::vector<std::string> words;
    for (absl::string_view w : absl::StrSplit(sentence, absl::ByAnyChar(" ,:-()\""))) {
      if (!w.empty()) words.emplace_back(w);
    }
    if (words.empty()) continue;
    std::string last = words.back();
    for (char& c : last) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (DanglingEnd(last)) return "ends in \"" + last + "\"";
    if (words.size() == 1) return "is the one word \"" + last + "\"";
  }
  return "";
}

}  // namespace negrasp::parser
