#include "services/parser/rules/tokenizer.h"

#include <cctype>

#include "common/text/negation_vocabulary.h"
#include "common/text/text.h"

namespace negrasp::parser::rules {

namespace {

// One left-to-right pass over the text; each Take* step consumes the byte at i_ and any bytes
// that belong with it.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::vector<Token> Run() {
    for (i_ = 0; i_ < text_.size(); ++i_) {
      const unsigned char c = At(i_);
      if (TakeThreeByteMark()) continue;
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        FlushWord();
        space_ = true;
      } else if (std::isalnum(c) || c >= 0x80) {
        word_.push_back(static_cast<char>(c));
      } else if (c == '\'') {
        TakeApostrophe();
      } else if (c == '-') {
        TakeHyphen();
      } else {
        TakeMark(c);
      }
    }
    FlushWord();
    return std::move(out_);
  }

 private:
  unsigned char At(size_t k) const {
    return k < text_.size() ? static_cast<unsigned char>(text_[k]) : 0;
  }

  void FlushWord() {
    if (word_.empty()) return;
    Token t;
    t.text = word_;
    for (char c : word_) {
      t.lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
    t.lower = text::FoldContraction(t.lower);
    t.space_before = space_;
    t.hyphen_before = hyphen_;
    out_.push_back(std::move(t));
    word_.clear();
    space_ = false;
    hyphen_ = false;
  }

  void Punct(TokenKind kind, std::string s) {
    FlushWord();
    Token t;
    t.text = s;
    t.lower = s;
    t.kind = kind;
    t.space_before = space_;
    out_.push_back(std::move(t));
    space_ = false;
    hyphen_ = false;
  }

  // Three-byte punctuation: “ ” (quotes), — – (dashes); apostrophes were folded before.
  bool TakeThreeByteMark() {
    if (At(i_) != 0xE2 || At(i_ + 1) != 0x80) return false;
    const unsigned char d = At(i_ + 2);
    if (d == 0x9C || d == 0x9D) {
      i_ += 2;
      Punct(TokenKind::kQuote, "\"");
      return true;
    }
    if (d == 0x93 || d == 0x94) {
      i_ += 2;
      Punct(TokenKind::kDash, "-");
      return true;
    }
    return false;
  }

  // Inside a word ("don't"), a possessive "'s" of its own, or a quote.
  void TakeApostrophe() {
    if (!word_.empty() && std::isalpha(At(i_ + 1))) {
      if ((At(i_ + 1) == 's' || At(i_ + 1) == 'S') && !std::isalnum(At(i_ + 2))) {
        FlushWord();
        word_ = "'";
        return;
      }
      word_.push_back('\'');
      return;
    }
    Punct(TokenKind::kQuote, "'");
  }

  // A hyphen joins two words ("off-limits"); otherwise a run of them is one dash.
  void TakeHyphen() {
    if (!word_.empty() && std::isalnum(At(i_ + 1))) {
      FlushWord();
      hyphen_ = true;
      return;
    }
    while (At(i_ + 1) == '-') ++i_;
    Punct(TokenKind::kDash, "-");
  }

  void TakeMark(unsigned char c) {
    switch (c) {
      case ',':
        Punct(TokenKind::kComma, ",");
        break;
      case ';':
        Punct(TokenKind::kSemicolon, ";");
        break;
      case ':':
        Punct(TokenKind::kColon, ":");
        break;
      case '.':
      case '!':
      case '?': {
        std::string s(1, static_cast<char>(c));
        while (At(i_ + 1) == '.' || At(i_ + 1) == '!' || At(i_ + 1) == '?') {
          s.push_back(static_cast<char>(At(i_ + 1)));
          ++i_;
        }
        Punct(TokenKind::kTerminal, s);
        break;
      }
      case '(':
      case '[':
        Punct(TokenKind::kOpen, "(");
        break;
      case ')':
      case ']':
        Punct(TokenKind::kClose, ")");
        break;
      case '"':
        Punct(TokenKind::kQuote, "\"");
        break;
      default:
        // Any other symbol ("/", "&") stands alone as a word so phrases do not run across it.
        FlushWord();
        word_.push_back(static_cast<char>(c));
        FlushWord();
        break;
    }
  }

  const std::string_view text_;
  size_t i_ = 0;
  std::vector<Token> out_;
  std::string word_;
  bool space_ = false;
  bool hyphen_ = false;
};

}  // namespace

std::vector<Token> Tokenize(std::string_view raw) {
  // Fold the typographic apostrophes ’ ‘ into ASCII first.
  const std::string folded = text::FoldTypographicApostrophes(raw);
  return Scanner(folded).Run();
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
