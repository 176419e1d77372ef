#pragma once
// English word stems from Snowball (Debian's libstemmer, the "english" = Porter2 algorithm), so
// the rule parser matches a part name in any number ("blade" / "blades", "battery" /
// "batteries", "ear piece" / "ear pieces") without hand-written inflection rules.
//
//   Stem("batteries") == Stem("battery")   // "batteri"
//   SameNoun("blades", "blade") == true;  SameNoun("handled", "handle") == false
//
// Not a lemmatiser: a stem need not be a word ("batteri"), so stems are only ever compared.
//
// Thread-safe: each thread uses its own Snowball stemmer (the library's are not shareable).

#include <string>
#include <string_view>

namespace negrasp::parser {

// The Snowball English stem of a lower-case word.
std::string Stem(std::string_view lower_word);

// True when `token` is `word` or another number of the same noun: equal stems, and not a verb
// form of it, the word grown by -ing or -ed ("handling", "handled" are not "handle").
bool SameNoun(std::string_view token, std::string_view word);

}  // namespace negrasp::parser
