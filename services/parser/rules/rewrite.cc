// Analysis::Rewrite: prompt A from the tokens a parse kept. The steps, in order: every removed
// clause takes its punctuation and connective with it (TakePunctuation); the rest is cut into
// sentences; each loses quotes, doubled marks, unmatched parentheses and dangling connectives,
// and is dropped when only fillers are left (MergePunctuation, BalanceParentheses, TrimSentence);
// a label left alone becomes a grasp sentence (LabelPart), a leading "while lifting" becomes
// "lift" (DropLeadingWhile), a verbless fragment gets the grasp frame (FrameFragment); the final
// mark is kept when the instruction had one.

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <optional>

#include "services/parser/rules/analysis.h"
#include "services/parser/rules/word_classes.h"

namespace negrasp::parser::rules {

namespace {

using Sentence = std::vector<const Token*>;

bool IsConnective(const Token& t, std::initializer_list<const char*> words) {
  if (!IsWord(t)) return false;
  for (const char* w : words) {
    if (t.lower == w) return true;
  }
  return false;
}

// The kept tokens, cut after every terminal mark.
std::vector<Sentence> SplitSentences(const std::vector<Token>& tokens,
                                     const std::vector<bool>& removed) {
  std::vector<Sentence> sentences(1);
  for (size_t k = 0; k < tokens.size(); ++k) {
    if (removed[k]) continue;
    sentences.back().push_back(&tokens[k]);
    if (IsTerminal(tokens[k])) sentences.emplace_back();
  }
  return sentences;
}

// Quotes and leading punctuation dropped; of two adjacent marks the stronger kept.
Sentence MergePunctuation(const Sentence& s) {
  const auto rank = [](TokenKind k) {
    return k == TokenKind::kTerminal    ? 4
           : k == TokenKind::kSemicolon ? 3
           : k == TokenKind::kColon     ? 2
                                        : 1;
  };
  Sentence out;
  for (const Token* t : s) {
    if (t->kind == TokenKind::kQuote) continue;
    if (IsPunct(*t) && t->kind != TokenKind::kOpen) {
      if (out.empty()) continue;  // leading punctuation.
      if (IsPunct(*out.back()) && out.back()->kind != TokenKind::kClose) {
        if (t->kind == TokenKind::kClose) {
          out.push_back(t);
        } else if (rank(t->kind) >= rank(out.back()->kind)) {
          out.back() = t;
        }
        continue;
      }
    }
    out.push_back(t);
  }
  return out;
}

// ")" without "(" dropped; when a "(" stays open, every parenthesis goes.
Sentence BalanceParentheses(const Sentence& s) {
  int depth = 0;
  Sentence balanced;
  for (const Token* t : s) {
    if (t->kind == TokenKind::kOpen) {
      ++depth;
    } else if (t->kind == TokenKind::kClose) {
      if (depth == 0) continue;
      --depth;
    }
    balanced.push_back(t);
  }
  if (depth > 0) {
    balanced.erase(std::remove_if(balanced.begin(), balanced.end(),
                                  [](const Token* t) {
                                    return t->kind == TokenKind::kOpen ||
                                           t->kind == TokenKind::kClose;
                                  }),
                   balanced.end());
  }
  return balanced;
}

// Leading connectives ("and grasp ..." → "grasp ...") and marks, trailing connectives and inner
// marks before the end; nullopt when only fillers are left.
std::optional<Sentence> TrimSentence(Sentence s) {
  while (!s.empty() && IsConnective(*s.front(), {"and", "but", "yet", "or", "so"})) {
    s.erase(s.begin());
  }
  while (!s.empty() && IsPunct(*s.front()) && s.front()->kind != TokenKind::kOpen) {
    s.erase(s.begin());
  }
  const Token* terminal = nullptr;
  if (!s.empty() && IsTerminal(*s.back())) {
    terminal = s.back();
    s.pop_back();
  }
  while (!s.empty() && (IsConnective(*s.back(), {"and", "but", "or", "yet", "while", "so"}) ||
                        IsInnerPunct(*s.back()))) {
    s.pop_back();
  }
  bool content = false;
  for (const Token* t : s) {
    if (IsWord(*t) && !In(Fillers(), t->lower)) content = true;
  }
  if (!content) return std::nullopt;
  if (terminal != nullptr) s.push_back(terminal);
  return s;
}

// A finite verb anywhere: "the handle is the only part" is a sentence, not a fragment.
bool HasFiniteVerb(const std::vector<Sentence>& sentences) {
  for (const Sentence& s : sentences) {
    for (const Token* t : s) {
      if (In(GraspVerbs(), t->lower) || t->lower == "up" || t->lower == "is" || t->lower == "are" ||
          t->lower == "may" || t->lower == "should" || t->lower == "must") {
        return true;
      }
    }
  }
  return false;
}

// The tokens as text: words spaced, "'s" and hyphenated words joined, no space inside "( ".
std::string Render(const Sentence& s) {
  std::string sentence;
  const Token* prev = nullptr;
  for (const Token* t : s) {
    if (prev != nullptr) {
      const bool adjacent = (t - prev) == 1;
      if (IsWord(*t)) {
        if (t->hyphen_before && adjacent) {
          sentence += "-";
        } else if (!(t->lower == "'s" && adjacent) && t->lower != "'s") {
          sentence += " ";
        }
      } else if (t->kind == TokenKind::kOpen || t->kind == TokenKind::kDash) {
        sentence += " ";
      }
      if (prev->kind == TokenKind::kOpen && IsWord(*t) && sentence.back() == ' ') {
        sentence.pop_back();
      }
    }
    sentence += t->text;
    prev = t;
  }
  return sentence;
}

// "while you lift the mug" → "lift the mug"; "while lifting the kettle" → "lift the kettle".
void DropLeadingWhile(const Sentence& s, std::string* sentence) {
  const std::string& w0 = s[0]->lower;
  if (w0 != "while" && w0 != "whilst" && w0 != "when") return;
  if (s[1]->lower == "you" && s.size() > 2) {
    *sentence = sentence->substr(s[0]->text.size() + 1 + 4);
    return;
  }
  const std::string& ing = s[1]->lower;
  const std::string base = GraspVerbBase(ing);
  if (!base.empty()) *sentence = base + sentence->substr(s[0]->text.size() + 1 + ing.size());
}

// A fragment that starts with its part or a preposition gets the grasp frame around it.
void FrameFragment(const Sentence& s, const std::string& display, std::string* sentence) {
  const std::string first = s.front()->lower;
  const bool part_first = first == "the" || first == "its" || first == "their";
  const bool preposition_first =
      first == "by" || first == "from" || first == "at" || first == "around";
  if (!part_first && !preposition_first) return;
  (*sentence)[0] = static_cast<char>(std::tolower(static_cast<unsigned char>((*sentence)[0])));
  *sentence = "Grasp the " + display + (part_first ? " by " : " ") + *sentence;
}

}  // namespace

void Analysis::TakePunctuation(size_t b, size_t e, std::vector<bool>* removed_ptr) const {
  std::vector<bool>& removed = *removed_ptr;
  const size_t n = tokens_.size();
  size_t prev = b == 0 ? n : b - 1;  // index of the kept token before the span (n = none).
  while (prev != n && removed[prev] && prev > 0) --prev;
  if (prev != n && removed[prev]) prev = n;
  size_t next = e;
  while (next < n && removed[next]) ++next;
  bool more_after = false;
  for (size_t k = next + 1; k < n && !more_after; ++k) {
    more_after = !removed[k] && IsWord(tokens_[k]);
  }
  const bool sentence_start = prev == n || IsTerminal(tokens_[prev]);
  const bool prev_is_punct = prev != n && IsInnerPunct(tokens_[prev]);
  if (prev_is_punct && next < n && IsConnective(tokens_[next], {"and", "but", "so"})) {
    // "hot after use; avoid it and hold the handle" → "hot after use; hold the handle".
    removed[next] = true;
  } else if (next < n && IsInnerPunct(tokens_[next]) && more_after && !sentence_start &&
             !prev_is_punct) {
    // "do it without touching the handle; hold ..." keeps its ";".
  } else if (next < n && IsInnerPunct(tokens_[next]) && more_after) {
    removed[next] = true;
    const size_t after = next + 1;
    if (after < n && IsConnective(tokens_[after], {"and", "but", "yet", "so"})) {
      removed[after] = true;
    }
  } else if (next >= n || IsTerminal(tokens_[next])) {
    if (prev != n && IsInnerPunct(tokens_[prev])) {
      removed[prev] = true;
    } else if (sentence_start && next < n && more_after) {
      removed[next] = true;  // the whole sentence is gone.
    }
  } else if (next < n && IsWord(tokens_[next])) {
    // "not by the handle but by the body" → "by the body".
    const std::string& w = tokens_[next].lower;
    if (w == "but" || (sentence_start && (w == "and" || w == "so" || w == "yet"))) {
      removed[next] = true;
    }
  }
}

std::vector<bool> Analysis::RemovedWithPunctuation() const {
  // Punctuation a removed clause takes with it.
  std::vector<bool> removed = removed_;
  for (const auto& [b, e] : spans_) TakePunctuation(b, e, &removed);
  return removed;
}

std::string Analysis::LabelPart(const Sentence& s) const {
  // "Handle: fine." / "Body - do." (what a label list leaves) → the label's words.
  size_t sep = 0;
  while (sep < s.size() && IsWord(*s[sep])) ++sep;
  if (sep == 0 || sep + 1 >= s.size() || sep + 4 < s.size()) return "";
  const size_t first = static_cast<size_t>(s[0] - tokens_.data());
  const size_t at = static_cast<size_t>(s[sep] - tokens_.data());
  if (!IsLabelSeparator(at)) return "";
  for (size_t k = sep + 1; k < s.size(); ++k) {
    if (!IsWord(*s[k]) && !IsTerminal(*s[k])) return "";
  }
  for (const Mention& m : mentions_) {
    if (m.begin == first && m.end == at && !m.parts.empty()) {
      std::string words;
      for (size_t k = 0; k < sep; ++k) words += (k ? " " : "") + s[k]->lower;
      return words;
    }
  }
  return "";
}

bool Analysis::HadTerminal() const {
  for (auto it = tokens_.rbegin(); it != tokens_.rend(); ++it) {
    if (it->kind == TokenKind::kQuote) continue;
    return IsTerminal(*it);
  }
  return false;
}

std::string Analysis::Rewrite(const std::string& display, const std::string& fallback_part) const {
  std::vector<Sentence> clean;
  for (const Sentence& s : SplitSentences(tokens_, RemovedWithPunctuation())) {
    if (std::optional<Sentence> t = TrimSentence(BalanceParentheses(MergePunctuation(s)))) {
      clean.push_back(std::move(*t));
    }
  }
  if (clean.empty()) {
    return "Grasp the " + display + (fallback_part.empty() ? "" : " by the " + fallback_part) + ".";
  }
  const bool has_verb = HasFiniteVerb(clean);
  std::string out;
  for (size_t si = 0; si < clean.size(); ++si) {
    if (!out.empty()) out += " ";
    if (const std::string part = LabelPart(clean[si]); !part.empty()) {
      out += "Grasp the " + display + " by the " + part + ".";
      continue;
    }
    std::string sentence = Render(clean[si]);
    if (si == 0 && clean[0].size() > 1) DropLeadingWhile(clean[0], &sentence);
    if (si == 0 && !has_verb) FrameFragment(clean[0], display, &sentence);
    sentence[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(sentence[0])));
    out += sentence;
  }
  // Keep a final mark when the instruction had one.
  if (HadTerminal() && !out.empty() && out.back() != '.' && out.back() != '!' &&
      out.back() != '?') {
    out += ".";
  }
  return out;
}

}  // namespace negrasp::parser::rules
