// Analysis: where a negation's scope, a clause, a sentence and a label start and end, and what
// a removed clause takes with it (its reason, its courtesy, the words before its cue).

#include "services/parser/rules/analysis.h"
#include "services/parser/rules/word_classes.h"

namespace negrasp::parser::rules {

bool Analysis::CommaContinuesList(size_t comma) const {
  size_t j = comma + 1;
  bool conj = false;
  if (WordAt(j, "and") || WordAt(j, "or") || WordAt(j, "nor")) {
    conj = true;
    ++j;
  }
  while (j < tokens_.size() && In(Determiners(), tokens_[j].lower)) ++j;
  for (const Mention& m : mentions_) {
    if (m.begin != j || (m.parts.empty() && m.alt.empty())) continue;
    if (conj) return true;
    const size_t after = m.end;
    // "Not allowed: spout, lid." - the last item of a list ends the sentence.
    return after >= tokens_.size() || IsTerminal(tokens_[after]) ||
           tokens_[after].kind == TokenKind::kComma || WordAt(after, "and") ||
           WordAt(after, "or") || WordAt(after, "nor");
  }
  return false;
}

size_t Analysis::ScopeEnd(size_t s) const {
  bool has_content = false;
  size_t j = s;
  for (; j < tokens_.size(); ++j) {
    const Token& t = tokens_[j];
    if (t.kind == TokenKind::kQuote) continue;
    if (IsPunct(t)) {
      if (t.kind == TokenKind::kComma && CommaContinuesList(j)) continue;
      break;
    }
    if (In(ClauseConnectives(), t.lower)) break;
    if (t.lower == "as" && (WordAt(j + 1, "it") || WordAt(j + 1, "they"))) break;
    if (j > s) {
      if ((t.lower == "and" || t.lower == "or") && j + 1 < tokens_.size()) {
        Cue next_cue;
        if (CueAt(j + 1, &next_cue)) break;
        if (has_content && StartsClause(Lower(j + 1))) break;
      }
      Cue inner;
      // "do not touch anything else" keeps its exclusive object in scope.
      if (t.lower != "not" && t.lower != "nor" && CueAt(j, &inner) && inner.strong && !inner.post &&
          inner.role != CueRole::kExclusive) {
        break;
      }
    }
    // A pronoun, a part, or any noun phrase ("the wedge") is content: "and hold ..." after it
    // starts a new clause.
    if (In(Pronouns(), t.lower) || In(Determiners(), t.lower)) has_content = true;
    for (const Mention& m : mentions_) {
      if (m.begin == j) has_content = true;
    }
  }
  return j;
}

size_t Analysis::ClauseEnd(size_t j) const {
  for (; j < tokens_.size(); ++j) {
    const Token& t = tokens_[j];
    if (IsPunct(t)) break;
    if ((t.lower == "and" || t.lower == "but" || t.lower == "while") &&
        StartsClause(Lower(j + 1))) {
      break;
    }
  }
  return j;
}

size_t Analysis::ExtendReason(size_t e) const {
  // "No contact with the spout, please;": the courtesy goes with the clause.
  if (e + 1 < tokens_.size() && tokens_[e].kind == TokenKind::kComma && WordAt(e + 1, "please") &&
      (e + 2 >= tokens_.size() || IsPunct(tokens_[e + 2]))) {
    e += 2;
  } else if (WordAt(e, "please")) {
    ++e;
  }
  for (int guard = 0; guard < 3 && e < tokens_.size(); ++guard) {
    if (tokens_[e].kind == TokenKind::kOpen) {
      size_t k = e + 1;
      while (k < tokens_.size() && tokens_[k].kind != TokenKind::kClose &&
             !IsTerminal(tokens_[k])) {
        ++k;
      }
      if (k < tokens_.size() && tokens_[k].kind == TokenKind::kClose) {
        e = k + 1;
        continue;
      }
      return e;
    }
    size_t j = e;
    const bool punct = IsInnerPunct(tokens_[j]);
    if (punct) ++j;
    if (j >= tokens_.size() || !IsWord(tokens_[j])) return e;
    const std::string& w = tokens_[j].lower;
    static const auto* const kReason =
        new WordSet{"because", "since", "as", "lest", "otherwise", "given", "so"};
    static const auto* const kModal =
        new WordSet{"is",    "'s",  "could", "might", "may", "can",     "will",  "gets", "get",
                    "would", "are", "tends", "was",   "has", "smudges", "bends", "comes"};
    bool reason = In(*kReason, w);
    if (!reason && (w == "it" || w == "they" || w == "it's") &&
        (w == "it's" || In(*kModal, Lower(j + 1)))) {
      reason = true;
    }
    if (!reason) return e;
    const size_t end = ClauseEnd(j + 1);
    for (size_t k = j; k < end; ++k) {
      if (In(GraspVerbs(), tokens_[k].lower)) return e;  // a grasp clause, not a reason.
      Cue inner;
      if (CueAt(k, &inner)) return e;  // "..., so don't touch it": a negation of its own.
    }
    e = end;
  }
  return e;
}

size_t Analysis::ExtendBack(size_t b) const {
  while (b > 0) {
    const Token& t = tokens_[b - 1];
    if (IsWord(t) && In(ExtensionWords(), t.lower)) {
      --b;
      continue;
    }
    // "it is forbidden to ...", "it's not ...", "there is zero contact", "there must be no ...".
    if (b >= 2 && (Lower(b - 2) == "it" || Lower(b - 2) == "there") &&
        (Lower(b - 1) == "is" || Lower(b - 1) == "'s" || Lower(b - 1) == "are")) {
      b -= 2;
      continue;
    }
    if (Lower(b - 1) == "there" && (WordAt(b, "must") || WordAt(b, "should"))) {
      --b;
      continue;
    }
    // "but whatever you do, don't touch the handle": the aside belongs to the negation.
    if (b >= 4 && tokens_[b - 1].kind == TokenKind::kComma && Lower(b - 4) == "whatever" &&
        Lower(b - 3) == "you" && Lower(b - 2) == "do") {
      b -= 4;
      continue;
    }
    break;
  }
  return b;
}

size_t Analysis::SentenceStart(size_t at) const {
  while (at > 0 && !IsTerminal(tokens_[at - 1])) --at;
  return at;
}

size_t Analysis::LabelStart(size_t separator) const {
  size_t b = separator;
  // Labels are separated by sentence marks, ";", ",", another label's separator, "/" or "|".
  while (b > 0 && !IsTerminal(tokens_[b - 1]) && tokens_[b - 1].kind != TokenKind::kSemicolon &&
         tokens_[b - 1].kind != TokenKind::kComma && !IsLabelSeparator(b - 1) &&
         tokens_[b - 1].lower != "/" && tokens_[b - 1].lower != "|") {
    --b;
  }
  return b;
}

size_t Analysis::SkipLabel(size_t s) const {
  // "Avoid: the spout", "Forbidden parts: chuck, battery", "Not allowed: spout".
  // Not across a pronoun or a new clause: "don't grab it - lift the mug" is no label.
  for (size_t k = s; k < tokens_.size() && k <= s + 2; ++k) {
    if (IsLabelSeparator(k)) return StartsClause(Lower(k + 1)) ? s : k + 1;
    if (!IsWord(tokens_[k]) || In(Pronouns(), tokens_[k].lower)) break;
    for (const Mention& m : mentions_) {
      if (m.begin == k) return s;
    }
  }
  // "Do not, under any circumstances, put a finger on the chuck": skip the aside; "Never, ever
  // touch the lid": skip the comma. "Don't rush, hold the mug" starts a new clause instead.
  if (s < tokens_.size() && tokens_[s].kind == TokenKind::kComma) {
    for (size_t k = s + 1; k < tokens_.size() && k <= s + 6; ++k) {
      if (tokens_[k].kind == TokenKind::kComma) return k + 1;
      if (!IsWord(tokens_[k])) break;
      bool mention = false;
      for (const Mention& m : mentions_) mention = mention || m.begin == k;
      if (mention) break;
    }
    if (s + 1 < tokens_.size() && IsWord(tokens_[s + 1]) && !StartsClause(Lower(s + 1))) {
      return s + 1;
    }
  }
  return s;
}

}  // namespace negrasp::parser::rules
