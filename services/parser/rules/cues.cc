#include "services/parser/rules/cues.h"

#include <algorithm>

#include "absl/strings/match.h"
#include "absl/strings/str_split.h"
#include "services/parser/rules/word_classes.h"

namespace negrasp::parser::rules {

namespace {

// The shared negation table (common/text/negation_vocabulary.h), split into words once.
const std::vector<TableCue>& TableCues() {
  static const auto* const k = [] {
    auto* out = new std::vector<TableCue>;
    for (const text::NegationCue& c : text::NegationCueTable()) {
      out->push_back({absl::StrSplit(c.phrase, ' ', absl::SkipEmpty()), &c});
    }
    return out;
  }();
  return *k;
}
}  // namespace

const std::unordered_map<std::string, std::vector<const TableCue*>>& CuesByFirstWord() {
  static const auto* const k = [] {
    auto* out = new std::unordered_map<std::string, std::vector<const TableCue*>>;
    for (const TableCue& c : TableCues()) (*out)[c.words.front()].push_back(&c);
    return out;
  }();
  return *k;
}

const std::vector<std::string>& Keepers() {
  for (const TableCue& c : TableCues()) {
    if (c.cue->role == CueRole::kKeepOff) return c.cue->after_one_of;
  }
  static const std::vector<std::string> kNone;
  return kNone;
}

bool IsLabelSeparator(const std::vector<Token>& tokens, size_t k) {
  if (k >= tokens.size()) return false;
  const Token& t = tokens[k];
  return t.kind == TokenKind::kColon || t.kind == TokenKind::kDash || t.lower == "=";
}

const text::NegationCue* LongestCueAt(const std::vector<Token>& tokens, size_t i, size_t* length,
                                      size_t* close) {
  const text::NegationCue* best = nullptr;
  size_t best_words = 0;
  const auto& index = CuesByFirstWord();
  const auto candidates = index.find(tokens[i].lower);
  if (candidates == index.end()) return nullptr;
  for (const TableCue* entry : candidates->second) {
    const TableCue& c = *entry;
    if (c.words.size() <= best_words) continue;
    size_t at = i;
    size_t gap_close = 0;
    bool ok = true;
    for (size_t k = 0; k < c.words.size() && ok; ++k) {
      if (c.words[k] == "...") {
        // "leave ... alone": the closing word within eight words, no punctuation between.
        ok = false;
        for (size_t j = at + 1; j < tokens.size() && j <= at + 8 && IsWord(tokens[j]); ++j) {
          if (tokens[j].lower == c.words[k + 1]) {
            gap_close = j;
            at = j;
            ok = true;
            break;
          }
        }
        ++k;  // the closing word is matched.
        if (ok) ++at;
        continue;
      }
      ok = at < tokens.size() && IsWord(tokens[at]) && tokens[at].lower == c.words[k];
      ++at;
    }
    if (!ok) continue;
    if (!c.cue->after_one_of.empty()) {
      // "keep your fingers off", "anything but": the context word within four words before.
      bool context = false;
      bool hand_between = false;
      for (size_t k = 1; k <= 4 && k <= i && !context; ++k) {
        if (IsPunct(tokens[i - k])) break;
        const auto& ctx = c.cue->after_one_of;
        context = std::find(ctx.begin(), ctx.end(), tokens[i - k].lower) != ctx.end();
        hand_between = hand_between || (!context && In(HandWords(), tokens[i - k].lower));
      }
      // "with all five fingers but the fingers must not touch the headband": a universal over the
      // hand is no exception over the object's parts, so "but" is a plain conjunction there.
      if (!context || (c.cue->role == CueRole::kExceptAfterAny && hand_between)) continue;
    }
    best = c.cue;
    best_words = c.words.size();
    *length = gap_close != 0 ? 1 : at - i;
    *close = gap_close;
  }
  return best;
}

namespace {

// "never mind the label", "not only ... but also": the shared list of non-negations.
bool NonNegatingAt(const std::vector<Token>& tokens, size_t i) {
  std::vector<std::string> words;
  for (size_t k = i; k < tokens.size() && k < i + 4 && IsWord(tokens[k]); ++k) {
    words.push_back(tokens[k].lower);
  }
  return text::NonNegatingPhraseAt(words, 0) > 0;
}

// The nearest keeper ("keep", "fingers", ...) within four words before `at`, or `at`.
size_t KeeperBefore(const std::vector<Token>& tokens, size_t at) {
  const auto& keepers = Keepers();
  for (size_t k = 1; k <= 4 && k <= at; ++k) {
    if (IsPunct(tokens[at - k])) break;
    if (std::find(keepers.begin(), keepers.end(), LowerAt(tokens, at - k)) != keepers.end()) {
      return at - k;
    }
  }
  return at;
}

// How the table cue `match` at tokens[i] scopes; false when it is no cue in this place.
bool ScopeByRole(const std::vector<Token>& tokens, size_t i, const text::NegationCue& match,
                 size_t close, Cue* cue) {
  static const auto* const kPassive =
      new WordSet{"be", "get", "to", "allowed", "permitted", "ever", "once"};
  cue->role = match.role;
  const std::string& next = LowerAt(tokens, cue->end);
  switch (match.role) {
    case CueRole::kNegator:
      cue->post_ok = In(*kPassive, next);
      return true;
    case CueRole::kAvoid:
      if (next == "of") ++cue->end;
      return true;
    case CueRole::kNoContact:
      if (next == "with" || next == "on" || next == "of" || next == "at") ++cue->end;
      cue->post_ok = true;  // "the spout should see no contact (at all)".
      return true;
    case CueRole::kWithout:
    case CueRole::kNeither:
    case CueRole::kExcept:
    case CueRole::kExceptAfterAny:
    case CueRole::kRefrain:
    case CueRole::kExclusive:
      return true;
    case CueRole::kKeepOff:
    case CueRole::kAwayFrom:
      cue->strong = false;
      cue->strip_begin = KeeperBefore(tokens, i);
      return true;
    case CueRole::kLeaveAlone:
      cue->leave = true;
      cue->leave_close = close;
      return true;
    case CueRole::kPredicate:
      cue->post = true;
      // "a no-go zone".
      if (match.phrase == "no go" && (next == "zone" || next == "area")) ++cue->end;
      return true;
    case CueRole::kRestrictive:
      return !(i > 0 && LowerAt(tokens, i - 1) == "not");  // "not only" restricts nothing.
    case CueRole::kLabelValue:
      // "Head: no." - only as the whole value of a label.
      return i > 0 && IsLabelSeparator(tokens, i - 1) &&
             (cue->end >= tokens.size() || IsPunct(tokens[cue->end]));
  }
  return false;
}

}  // namespace

bool CueAt(const std::vector<Token>& tokens, size_t i, Cue* cue) {
  if (!IsWord(tokens[i]) || NonNegatingAt(tokens, i)) return false;
  size_t length = 0;
  size_t close = 0;
  const text::NegationCue* match = LongestCueAt(tokens, i, &length, &close);
  *cue = Cue{};
  cue->begin = i;
  cue->end = i + length;
  cue->strip_begin = i;
  if (match == nullptr) {
    // A contraction of not the table lacks ("hadn't") still negates, as the cue finder says.
    if (!absl::EndsWith(tokens[i].lower, "n't")) return false;
    cue->end = i + 1;
    cue->post_ok = WordAt(tokens, i + 1, "be");
    return true;
  }
  return ScopeByRole(tokens, i, *match, close, cue);
}

}  // namespace negrasp::parser::rules
