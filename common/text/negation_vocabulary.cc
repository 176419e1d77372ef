#include "common/text/negation_vocabulary.h"

#include <algorithm>

#include "absl/strings/match.h"
#include "absl/strings/str_split.h"

namespace negrasp::text {
namespace {

// Where "off" and "but" are cues: after a keeper ("keep your fingers off") or a universal
// ("anything but the blade").
const std::vector<std::string>& Keepers() {
  static const auto* const k =
      new std::vector<std::string>{"keep",  "keeping", "keeps", "stay",   "staying", "stays",
                                   "hands", "fingers", "hand",  "finger", "steer",   "steering"};
  return *k;
}
const std::vector<std::string>& Universals() {
  static const auto* const k = new std::vector<std::string>{"anything",   "anywhere", "everything",
                                                            "everywhere", "any",      "all"};
  return *k;
}

std::vector<NegationCue> BuildTable() {
  using R = CueRole;
  std::vector<NegationCue> t;
  const auto add = [&](R role, std::vector<std::string> phrases, bool paper = false) {
    for (std::string& p : phrases) t.push_back({std::move(p), role, {}, paper});
  };
  add(R::kNegator, {"not", "never", "do not", "don't"}, /*paper=*/true);
  add(R::kNegator,
      {"does not", "did not", "must not", "doesn't", "didn't", "shouldn't", "mustn't", "cannot",
       "can't", "won't", "wouldn't", "isn't", "aren't", "couldn't", "nowhere"});
  // "under no circumstances", "at no point", "on no account", "in no case", "by no means": a
  // preposition and "no" negate whatever noun follows.
  add(R::kNegator, {"under no", "at no", "on no", "in no", "by no"});
  add(R::kAvoid, {"avoid"}, /*paper=*/true);
  add(R::kAvoid, {"avoiding", "avoids", "avoided", "avoidance of", "avoidance", "evade", "evading",
                  "dodge", "dodging", "shun"});
  add(R::kNoContact, {"no contact", "no contacting", "no touching", "no touch", "no fingers",
                      "no finger", "no hands", "no hand", "no grip", "no gripping", "no grasping",
                      "no grabbing", "no holding", "no pressure", "zero contact"});
  add(R::kWithout, {"without"}, /*paper=*/true);
  add(R::kNeither, {"neither"});
  add(R::kExcept, {"except"}, /*paper=*/true);
  add(R::kExcept, {"except for", "excepting", "excluding", "other than", "rather than",
                   "instead of", "apart from"});
  t.push_back({"but", R::kExceptAfterAny, Universals(), false});
  add(R::kRefrain, {"refrain"}, /*paper=*/true);
  add(R::kRefrain, {"refrain from", "refraining from", "refraining"});
  t.push_back({"off", R::kKeepOff, Keepers(), false});
  add(R::kAwayFrom, {"away from"}, /*paper=*/true);
  add(R::kAwayFrom, {"clear of", "keep clear", "stay clear"});
  add(R::kLeaveAlone, {"leave ... alone", "leaving ... alone", "leaves ... alone",
                       "leave ... untouched", "leaving ... untouched", "leave ... be"});
  add(R::kPredicate,
      {"untouched", "forbidden", "prohibited", "banned", "taboo", "off limits", "off limit",
       "out of bounds", "out of limits", "no go", "left alone", "left untouched"});
  add(R::kExclusive, {"nothing else", "nothing more", "no other part", "no other parts",
                      "nothing but", "nothing except", "nothing other than", "anything else",
                      "any other part", "everything else"});
  add(R::kRestrictive, {"only", "solely", "exclusively", "alone"});
  add(R::kLabelValue, {"no", "none"});
  return t;
}

// Words of a phrase, split once per cue.
struct SplitCue {
  const NegationCue* cue;
  std::vector<std::string> words;
};
const std::vector<SplitCue>& SplitTable() {
  static const auto* const k = [] {
    auto* out = new std::vector<SplitCue>;
    for (const NegationCue& c : NegationCueTable()) {
      out->push_back({&c, absl::StrSplit(c.phrase, ' ', absl::SkipEmpty())});
    }
    return out;
  }();
  return *k;
}

// True when the cue's words match at `i` (a "..." gap spans 1 to 8 words).
bool MatchesAt(const std::vector<std::string>& words, size_t i,
               const std::vector<std::string>& cue) {
  size_t at = i;
  for (size_t k = 0; k < cue.size(); ++k) {
    if (cue[k] == "...") {
      const std::string& close = cue[k + 1];
      for (size_t j = at + 1; j < words.size() && j <= at + 8; ++j) {
        if (words[j] == close) return MatchesAt(words, j, {cue.begin() + k + 1, cue.end()});
      }
      return false;
    }
    if (at >= words.size() || words[at] != cue[k]) return false;
    ++at;
  }
  return true;
}

bool ContextHolds(const std::vector<std::string>& words, size_t i, const NegationCue& cue) {
  if (cue.after_one_of.empty()) return true;
  for (size_t k = 1; k <= 4 && k <= i; ++k) {
    if (std::find(cue.after_one_of.begin(), cue.after_one_of.end(), words[i - k]) !=
        cue.after_one_of.end()) {
      return true;
    }
  }
  return false;
}

}  // namespace

const std::vector<NegationCue>& NegationCueTable() {
  static const auto* const kTable = new std::vector<NegationCue>(BuildTable());
  return *kTable;
}

std::string FoldContraction(std::string_view lower_word) {
  static const auto* const kMap = new std::vector<std::pair<std::string, std::string>>{
      {"dont", "don't"},         {"doesnt", "doesn't"},  {"didnt", "didn't"},
      {"shouldnt", "shouldn't"}, {"mustnt", "mustn't"},  {"isnt", "isn't"},
      {"wont", "won't"},         {"cant", "can't"},      {"arent", "aren't"},
      {"wouldnt", "wouldn't"},   {"couldnt", "couldn't"}};
  for (const auto& [from, to] : *kMap) {
    if (lower_word == from) return to;
  }
  return std::string(lower_word);
}

const std::vector<std::string>& NonNegatingPhrases() {
  static const auto* const k = new std::vector<std::string>{
      "not only",      "not just",     "never mind", "does not matter", "doesn't matter",
      "do not matter", "don't matter", "not matter", "no matter"};
  return *k;
}

size_t NonNegatingPhraseAt(const std::vector<std::string>& words, size_t i) {
  for (const std::string& p : NonNegatingPhrases()) {
    const std::vector<std::string> w = absl::StrSplit(p, ' ');
    if (MatchesAt(words, i, w)) return w.size();
  }
  return 0;
}

bool IsNegative(CueRole role) { return role != CueRole::kRestrictive; }

std::string FirstNegationCue(const std::vector<std::string>& words) {
  for (size_t i = 0; i < words.size(); ++i) {
    if (const size_t skip = NonNegatingPhraseAt(words, i); skip > 0) {
      i += skip - 1;
      continue;
    }
    // The longest cue starting here: "do not" rather than "do", "except for" over "except".
    const NegationCue* best = nullptr;
    size_t best_words = 0;
    for (const SplitCue& c : SplitTable()) {
      if (!IsNegative(c.cue->role) || c.cue->role == CueRole::kLabelValue ||
          c.words.size() <= best_words) {
        continue;
      }
      if (MatchesAt(words, i, c.words) && ContextHolds(words, i, *c.cue)) {
        best = c.cue;
        best_words = c.words.size();
      }
    }
    if (best != nullptr) return best->phrase;
    // Any contraction of not: "hadn't", "needn't", ...
    if (absl::EndsWith(words[i], "n't")) return words[i];
  }
  return "";
}

}  // namespace negrasp::text
