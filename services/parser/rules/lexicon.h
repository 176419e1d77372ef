#pragma once
// Lexicons: the phrases that name an object or one of its parts, per category, and the matcher
// that finds them in a token sequence.
//
//   CategoryLexicon mug = BuildKnownLexicon(*ontology::FindCategory("mug"));
//   size_t n = MatchAt(Tokenize("the handles"), 1, {"handle"});  // 1: either number matches
//
// A known category's lexicon holds its ontology part names and synonyms (a synonym two parts
// share stays with the first) and its object words; a left/right pair also gets its side-less
// phrase ("ear cup") as a group. The generic lexicon, for unknown categories, holds common part
// nouns and every synonym of the ontology, each with a snake_case key. Phrases are sorted
// longest first. Immutable once built.

#include <string>
#include <vector>

#include "common/ontology/ontology.h"
#include "services/parser/rules/tokenizer.h"

namespace negrasp::parser::rules {

struct Phrase {
  std::vector<std::string> words;
  int part = -1;  // part index (known category) or generic key index.
  bool object = false;
  int group = -1;  // side-less phrase of a left/right pair ("ear cup").
};

struct CategoryLexicon {
  // Null: the generic lexicon for unknown categories.
  const ontology::CategorySpec* spec = nullptr;
  std::vector<Phrase> phrases;           // longest first.
  std::vector<std::vector<int>> groups;  // left/right group → part indices.
  std::vector<int> part_group;           // part index → group, -1 when one-sided.
  std::vector<std::string> keys;         // generic lexicon: snake_case key per part index.
};

CategoryLexicon BuildKnownLexicon(const ontology::CategorySpec& spec);
CategoryLexicon BuildGenericLexicon();

// A token against one word of a phrase: the last word matches in either number (stemmed).
bool WordMatches(const std::string& token, const std::string& word, bool last);
// The number of tokens the phrase `words` matches at tokens[i], or 0.
size_t MatchAt(const std::vector<Token>& tokens, size_t i, const std::vector<std::string>& words);
// A single-word part name used as a verb: "grip the mug", "handle it with care".
bool UsedAsVerb(const std::vector<Token>& tokens, size_t i, const Phrase& phrase);

}  // namespace negrasp::parser::rules
