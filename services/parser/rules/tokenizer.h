#pragma once
// The rule parser's tokenizer: an instruction as words and punctuation marks, with the spacing
// and hyphenation the rewrite needs to put prompt A back together.
//
//   std::vector<Token> t = Tokenize("Don’t touch the mug's off-limits lid!");
//   // words "Don't" (lower "don't"), "touch", "the", "mug", "'s", "off", "limits"
//   // (hyphen_before), "lid", then the terminal "!".
//   PhraseWords("Ear cups") == {"ear", "cups"}
//
// Typographic apostrophes are folded (common/text), "dont" reads "don't", a possessive "'s" is a
// word of its own, "--" and the typographic dashes are one dash, and any other symbol ("/", "&")
// stands alone as a word. Not a sentence splitter: rules/scope.h finds clause boundaries.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace negrasp::parser::rules {

enum class TokenKind { kWord, kComma, kSemicolon, kColon, kTerminal, kDash, kOpen, kClose, kQuote };

struct Token {
  std::string text;   // as written.
  std::string lower;  // lower case, typographic apostrophes folded, "dont" → "don't".
  TokenKind kind = TokenKind::kWord;
  bool space_before = false;
  bool hyphen_before = false;  // "off-limits": "limits" joined to "off" by a hyphen.
};

inline bool IsWord(const Token& t) { return t.kind == TokenKind::kWord; }
inline bool IsPunct(const Token& t) {
  return t.kind != TokenKind::kWord && t.kind != TokenKind::kQuote;
}
inline bool IsTerminal(const Token& t) { return t.kind == TokenKind::kTerminal; }
// Punctuation inside a sentence that a removed clause may take with it.
inline bool IsInnerPunct(const Token& t) {
  return t.kind == TokenKind::kComma || t.kind == TokenKind::kSemicolon ||
         t.kind == TokenKind::kColon || t.kind == TokenKind::kDash;
}

std::vector<Token> Tokenize(std::string_view raw);

// The lower-case words of `phrase` as Tokenize reads them (punctuation dropped).
std::vector<std::string> PhraseWords(std::string_view phrase);

// The lower-case text of tokens[i], or "" past the end.
const std::string& LowerAt(const std::vector<Token>& tokens, size_t i);
// True when tokens[i] is the word `w` (lower case).
bool WordAt(const std::vector<Token>& tokens, size_t i, const char* w);

}  // namespace negrasp::parser::rules
