#include "services/parser/rules/tokenizer.h"

#include <cctype>

#include "common/instructions/negation_vocabulary.h"
#include "common/text/text.h"

namespace negrasp::parser::rules {

std::vector<Token> Tokenize(std::string_view raw) {
  // Fold the typographic apostrophes ’ ‘ into ASCII first.
  const std::string folded = text::FoldTypographicApostrophes(raw);
  const std::string_view text = folded;
  std::vector<Token> out;
  std::string word;
  bool space = false;
  bool hyphen = false;
  auto flush_word = [&]() {
    if (word.empty()) return;
    Token t;
    t.text = word;
    for (char c : word)
      t.lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    t.lower = instructions::FoldContraction(t.lower);
    t.space_before = space;
    t.hyphen_before = hyphen;
    out.push_back(std::move(t));
    word.clear();
    space = false;
    hyphen = false;
  };
  auto punct = [&](TokenKind kind, std::string s) {
    flush_word();
    Token t;
    t.text = s;
    t.lower = s;
    t.kind = kind;
    t.space_before = space;
    out.push_back(std::move(t));
    space = false;
    hyphen = false;
  };
  const auto at = [&](size_t k) -> unsigned char {
    return k < text.size() ? static_cast<unsigned char>(text[k]) : 0;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = at(i);
    // Three-byte punctuation: “ ” (quotes), — – (dashes); apostrophes were folded above.
    if (c == 0xE2 && at(i + 1) == 0x80) {
      const unsigned char d = at(i + 2);
      if (d == 0x9C || d == 0x9D) {
        i += 2;
        punct(TokenKind::kQuote, "\"");
        continue;
      }
      if (d == 0x93 || d == 0x94) {
        i += 2;
        punct(TokenKind::kDash, "-");
        continue;
      }
    }
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      flush_word();
      space = true;
      continue;
    }
    if (std::isalnum(c) || c >= 0x80) {
      word.push_back(static_cast<char>(c));
      continue;
    }
    if (c == '\'') {
      if (!word.empty() && std::isalpha(at(i + 1))) {
        if ((at(i + 1) == 's' || at(i + 1) == 'S') && !std::isalnum(at(i + 2))) {
          flush_word();
          word = "'";
          continue;
        }
        word.push_back('\'');
        continue;
      }
      punct(TokenKind::kQuote, "'");
      continue;
    }
    if (c == '-') {
      if (!word.empty() && std::isalnum(at(i + 1))) {
        flush_word();
        hyphen = true;
        continue;
      }
      while (at(i + 1) == '-') ++i;
      punct(TokenKind::kDash, "-");
      continue;
    }
    switch (c) {
      case ',':
        punct(TokenKind::kComma, ",");
        break;
      case ';':
        punct(TokenKind::kSemicolon, ";");
        break;
      case ':':
        punct(TokenKind::kColon, ":");
        break;
      case '.':
      case '!':
      case '?': {
        std::string s(1, static_cast<char>(c));
        while (at(i + 1) == '.' || at(i + 1) == '!' || at(i + 1) == '?') {
          s.push_back(static_cast<char>(at(i + 1)));
          ++i;
        }
        punct(TokenKind::kTerminal, s);
        break;
      }
      case '(':
      case '[':
        punct(TokenKind::kOpen, "(");
        break;
      case ')':
      case ']':
        punct(TokenKind::kClose, ")");
        break;
      case '"':
        punct(TokenKind::kQuote, "\"");
        break;
      default:
        // Any other symbol ("/", "&") stands alone as a word so phrases do not run across it.
        flush_word();
        word.push_back(static_cast<char>(c));
        flush_word();
        break;
    }
  }
  flush_word();
  return out;
}

std::vector<std::string> PhraseWords(std::string_view phrase) {
  std::vector<std::string> words;
  for (const Token& t : Tokenize(phrase)) {
    if (IsWord(t)) words.push_back(t.lower);
  }
  return words;
}

const std::string& LowerAt(const std::vector<Token>& tokens, size_t i) {
  static const std::string kEmpty;
  return i < tokens.size() ? tokens[i].lower : kEmpty;
}

bool WordAt(const std::vector<Token>& tokens, size_t i, const char* w) {
  return i < tokens.size() && IsWord(tokens[i]) && tokens[i].lower == w;
}

}  // namespace negrasp::parser::rules
