#include "services/parser/stemmer.h"

#include <libstemmer.h>

#include <memory>

namespace negrasp::parser {
namespace {

struct StemmerDeleter {
  void operator()(sb_stemmer* s) const { sb_stemmer_delete(s); }
};

sb_stemmer* ThreadStemmer() {
  // UTF-8 input; "english" is Porter2, part of every libstemmer build.
  thread_local std::unique_ptr<sb_stemmer, StemmerDeleter> stemmer(
      sb_stemmer_new("english", "UTF_8"));
  return stemmer.get();
}

// "handling", "handled" against "handle": a verb form is the word grown by -ing or -ed
// ("ring" against "rings" is not).
bool VerbFormOf(std::string_view token, std::string_view word) {
  const auto ends_with = [&](std::string_view end) {
    return token.size() >= end.size() && token.substr(token.size() - end.size()) == end;
  };
  return token.size() > word.size() && (ends_with("ing") || ends_with("ed"));
}

}  // namespace

std::string Stem(std::string_view lower_word) {
  sb_stemmer* stemmer = ThreadStemmer();
  if (stemmer == nullptr) return std::string(lower_word);  // out of memory: compare as written.
  const sb_symbol* out =
      sb_stemmer_stem(stemmer, reinterpret_cast<const sb_symbol*>(lower_word.data()),
                      static_cast<int>(lower_word.size()));
  if (out == nullptr) return std::string(lower_word);
  return std::string(reinterpret_cast<const char*>(out),
                     static_cast<size_t>(sb_stemmer_length(stemmer)));
}

bool SameNoun(std::string_view token, std::string_view word) {
  if (token == word) return true;
  // Different numbers of one noun share their first three letters; skip the stemmer otherwise.
  if (token.size() < 3 || word.size() < 3 || token.substr(0, 3) != word.substr(0, 3)) return false;
  if (VerbFormOf(token, word)) return false;
  // Porter2 also trims a singular "lens" to "len": a stem equal to the other word counts too.
  const std::string token_stem = Stem(token);
  const std::string word_stem = Stem(word);
  return token_stem == word_stem || token_stem == word || word_stem == token;
}

}  // namespace negrasp::parser
