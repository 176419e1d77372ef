// Analysis: what each kind of negation cue does once CueAt has found it (rules/cues.h): which
// parts it flags, what it reports unresolved, and which clause it strips from prompt A.

#include <algorithm>

#include "services/parser/rules/analysis.h"
#include "services/parser/rules/word_classes.h"

namespace negrasp::parser::rules {

void Analysis::ProcessExclusive(const Cue& cue) {
  // "touch the cap and nothing else", "nothing but the handle", "and no other part".
  const size_t s = cue.end;
  const size_t e = ScopeEnd(s);
  const std::vector<int> named_after = PartsIn(s, e);
  const std::vector<int> allowed = named_after.empty() ? KeptPartsBefore(cue.begin) : named_after;
  if (!ForbidAllBut(allowed)) {
    if (lex_.spec == nullptr) {
      Unresolved(cue.begin, e, "ambiguous_scope", "");
    } else {
      Unresolved(cue.begin, e, "no_part", "");
    }
    Strip(cue.strip_begin, ExtendReason(e));
    return;
  }
  if (named_after.empty() || SentenceStart(cue.begin) == cue.begin) {
    // The clause only restricts ("nothing else", "Nothing except the handle should be touched"):
    // it goes; prompt A falls back to the allowed part when nothing else is left.
    Strip(cue.strip_begin, ExtendReason(e));
  } else {
    // "Touch nothing but the handle" → "Touch the handle": only the cue words go.
    for (size_t k = cue.begin; k < cue.end; ++k) removed_[k] = true;
    spans_.push_back({cue.begin, cue.end});
    consumed_until_ = std::max(consumed_until_, cue.end);
  }
}

void Analysis::ProcessRestrictive(const Cue& cue) {
  // "only the handle", "only by its handle", "exclusively at the stem", "only grip the handle".
  static const auto* const kLead = new WordSet{
      "the",  "its", "their", "a",     "an",     "your",  "it",      "by",       "at",
      "from", "on",  "via",   "using", "around", "touch", "contact", "touching", "contacting"};
  std::vector<int> allowed;
  size_t j = cue.end;
  for (int skipped = 0; j < tokens_.size() && skipped < 4 && IsWord(tokens_[j]) &&
                        (In(*kLead, tokens_[j].lower) || In(GraspVerbs(), tokens_[j].lower));
       ++skipped) {
    ++j;
  }
  for (const Mention& m : mentions_) {
    if (m.begin == j) allowed = m.parts;
  }
  if (allowed.empty()) {
    // "by the handle only", "by the stem exclusively", "the handle is the only part".
    size_t k = cue.begin;
    for (int skipped = 0; k > 0 && skipped < 3 &&
                          (WordAt(k - 1, "the") || WordAt(k - 1, "is") || WordAt(k - 1, "are"));
         ++skipped) {
      --k;
    }
    for (const Mention& m : mentions_) {
      if (m.end == k || m.end == cue.begin) allowed = m.parts;
    }
  }
  if (allowed.empty()) return;  // "lift it only slightly": not about a part.
  if (lex_.spec == nullptr) {
    Unresolved(cue.begin, ClauseEnd(cue.begin), "ambiguous_scope", "");
    return;
  }
  ForbidAllBut(allowed);  // the sentence stays: "only" restricts a positive grasp.
}

bool Analysis::FlagLabelBefore(size_t at, size_t* label_begin) {
  // "Blade: forbidden", "Handle - don't", "Bowl = do not touch": the label names the part.
  if (at == 0 || !IsLabelSeparator(at - 1)) return false;
  const size_t b = LabelStart(at - 1);
  if (!FlagMentionsIn(b, at - 1)) return false;
  *label_begin = b;
  return true;
}

bool Analysis::LookBack(const Cue& cue, size_t* strip_begin) {
  // "the spout is off-limits", "the lid must not be touched": back to the clause start.
  const auto ends_mention = [&](size_t k) {
    for (const Mention& m : mentions_) {
      if (m.end == k && (!m.parts.empty() || !m.alt.empty())) return true;
    }
    return false;
  };
  const auto starts_list_item = [&](size_t k) {
    if (k >= tokens_.size()) return false;
    if (In(Determiners(), tokens_[k].lower)) return true;
    for (const Mention& m : mentions_) {
      if (m.begin == k) return true;
    }
    return false;
  };
  // First up to the nearest clause boundary; then, when that named no part, on over "and" to a
  // subject the clauses share ("the head gets hot and must not be gripped").
  for (int pass = 0; pass < 2; ++pass) {
    size_t b = cue.begin;
    while (b > 0 && IsWord(tokens_[b - 1])) {
      const std::string& w = tokens_[b - 1].lower;
      // "the spout and the lid are off-limits": a list of parts goes on past "and".
      if ((w == "and" || w == "or") && b >= 2 && ends_mention(b - 1) && starts_list_item(b)) {
        --b;
        continue;
      }
      if (w == "and" || w == "but" || w == "while" || w == "so" || w == "or" || w == "yet" ||
          w == "whereas" || w == "because" || w == "since") {
        if (pass == 0 || w != "and") break;
      }
      --b;
    }
    if (FlagMentionsIn(b, cue.begin)) {
      *strip_begin = b;
      return true;
    }
  }
  return false;
}

void Analysis::ProcessCue(const Cue& cue) {
  if (cue.role == CueRole::kRestrictive) {
    ProcessRestrictive(cue);
  } else if (cue.role == CueRole::kExclusive) {
    ProcessExclusive(cue);
  } else if (cue.role == CueRole::kLabelValue) {
    ProcessLabelValue(cue);
  } else if (cue.leave) {
    ProcessLeaveAlone(cue);
  } else {
    ProcessForward(cue);
  }
}

void Analysis::ProcessLabelValue(const Cue& cue) {
  // "Head: no.": the label before the separator is the part.
  size_t b = cue.begin;
  if (!FlagLabelBefore(cue.begin, &b)) {
    b = LabelStart(cue.begin - 1);
    ReportUnresolved(b, b, cue.begin - 1);
  }
  Strip(b, cue.end);
}

void Analysis::ProcessLeaveAlone(const Cue& cue) {
  // "leave the lid (completely) alone": the gap is the scope.
  size_t close = cue.leave_close + 1;
  while (close < tokens_.size() && (WordAt(close, "entirely") || WordAt(close, "completely") ||
                                    WordAt(close, "totally") || WordAt(close, "alone"))) {
    ++close;
  }
  bool found = FlagMentionsIn(cue.end, cue.leave_close);
  if (!found) {
    for (size_t k = cue.end; k < cue.leave_close; ++k) {
      if (In(Pronouns(), tokens_[k].lower)) {
        found = ResolvePronoun(cue.begin);
        break;
      }
    }
  }
  if (!found && lex_.spec == nullptr) found = CaptureNounPhrase(cue.end, cue.leave_close);
  if (!found) ReportUnresolved(cue.strip_begin, cue.end, cue.leave_close + 1);
  Strip(cue.strip_begin, ExtendReason(close));
}

size_t Analysis::FirstPartMentionIn(size_t s, size_t e) const {
  size_t first_mention = e;
  for (const Mention& m : mentions_) {
    if (m.begin >= s && m.end <= e && (!m.parts.empty() || !m.alt.empty())) {
      first_mention = std::min(first_mention, m.begin);
    }
  }
  return first_mention;
}

size_t Analysis::FirstOutcomeIn(size_t s, size_t e) const {
  // The first outcome word not inside a mention.
  for (size_t k = s; k < e; ++k) {
    bool inside = false;
    for (const Mention& m : mentions_) {
      if (k >= m.begin && k < m.end) inside = true;
    }
    // "go" is an outcome in "let go", a place in "go near the spout".
    const bool let_go = tokens_[k].lower != "go" || (k > 0 && Lower(k - 1) == "let");
    if (!inside && let_go && In(OutcomeWords(), tokens_[k].lower)) return k;
  }
  return e;
}

bool Analysis::ForbidAllButExcepted(const Cue& cue, size_t s, size_t e) {
  // "every part except the handle is off-limits", "all parts apart from the handle are
  // forbidden": the except clause names what stays allowed.
  bool universal = false;
  for (size_t k = 1; k <= 3 && k <= cue.begin; ++k) {
    const std::string& w = Lower(cue.begin - k);
    universal = universal || w == "every" || w == "all" || w == "everything";
  }
  bool negated_after = false;
  const size_t clause_end = ClauseEnd(s);
  for (size_t k = s; k < clause_end; ++k) {
    Cue later;
    negated_after = negated_after || (CueAt(k, &later) && (later.post || later.post_ok));
  }
  if (universal && negated_after && ForbidAllBut(PartsIn(s, e))) {
    Strip(SentenceStart(cue.begin), clause_end);
    return true;
  }
  return false;
}

bool Analysis::NamesTouching(size_t s, size_t e) const {
  static const auto* const kTouchWords =
      new WordSet{"touch",   "touched", "touching", "contact", "contacted", "grab",
                  "grabbed", "grip",    "gripped",  "grasp",   "grasped",   "hold",
                  "held",    "handle",  "handled",  "press",   "pressed"};
  bool touch_words = false;
  for (size_t k = s; k < e; ++k) touch_words = touch_words || In(*kTouchWords, Lower(k));
  return touch_words;
}

bool Analysis::FlagWithoutPartMention(const Cue& cue, const Cue& scoped, size_t s, size_t e,
                                      bool no_outcome, size_t* strip_begin) {
  bool found = false;
  // "the kettle itself": the object's main part.
  for (const Mention& m : mentions_) {
    if (!found && m.object && m.begin >= s && m.end <= e && WordAt(m.end, "itself")) {
      found = FlagObjectPart(m);
    }
  }
  // "do not touch anything else": every part but the ones kept before.
  for (size_t k = s; k < e && !found; ++k) {
    Cue inner;
    if (CueAt(k, &inner) && inner.role == CueRole::kExclusive) {
      found = ForbidAllBut(KeptPartsBefore(cue.begin));
    }
  }
  for (size_t k = s; k < e && !found; ++k) {
    if (In(Pronouns(), tokens_[k].lower)) {
      found = ResolvePronoun(cue.begin);
      break;
    }
  }
  if (!found) found = FlagLabelBefore(cue.strip_begin, strip_begin);
  if (!found && (scoped.post || scoped.post_ok)) found = LookBack(scoped, strip_begin);
  if (!found && cue.strong && lex_.spec == nullptr && no_outcome) {
    found = CaptureNounPhrase(s, e);
  }
  return found;
}

void Analysis::ProcessForward(const Cue& cue) {
  const size_t s = SkipLabel(cue.end);
  const size_t e = ScopeEnd(s);
  const size_t first_mention = FirstPartMentionIn(s, e);
  const size_t outcome = FirstOutcomeIn(s, e);
  if (cue.role == CueRole::kExcept && first_mention < e && ForbidAllButExcepted(cue, s, e)) {
    return;
  }
  // "it's not heavy", "the cap is not screwed on": a negated description, no prohibition,
  // unless the clause is about touching ("the blade is not safe to touch").
  static const auto* const kCopulas = new WordSet{"is", "are", "was", "were", "'s"};
  const bool touch_words = NamesTouching(s, e);
  const bool after_copula =
      cue.role == CueRole::kNegator && cue.begin > 0 && In(*kCopulas, Lower(cue.begin - 1));
  Cue scoped = cue;
  if (after_copula && touch_words) scoped.post_ok = true;
  bool found = false;
  bool outcome_only = after_copula && !touch_words && first_mention == e;
  size_t strip_begin = cue.strip_begin;
  if (outcome_only) {
    // A description: stripped from prompt A, flags nothing.
  } else if (outcome < first_mention) {
    // An outcome negation ("avoid dropping it"): nothing is forbidden.
    outcome_only = true;
  } else if (first_mention < e) {
    found = FlagMentionsIn(s, e);
    ReportUnknownInList(s, e);
  } else {
    found = FlagWithoutPartMention(cue, scoped, s, e, outcome == e, &strip_begin);
  }
  if (!found) {
    // A spatial phrase that names no thing ("hold it away from your face") is no negation.
    const bool names_thing = s < e && (WordAt(s, "the") || WordAt(s, "its") || WordAt(s, "any") ||
                                       In(Pronouns(), Lower(s)));
    if (!cue.strong && !names_thing) return;
    // Never silently: a negation tied to no vocabulary part is reported.
    if (!outcome_only) ReportUnresolved(cue.strip_begin, s, e);
  }
  Strip(strip_begin, ExtendReason(e));
}

}  // namespace negrasp::parser::rules
