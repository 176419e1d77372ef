#pragma once
// The one negation vocabulary of negrasp: every word or phrase that makes a part off-limits,
// with the role it plays in a sentence. Three readers share it (issue 17):
//   - the rule parser's cue recognisers (services/parser/rules/cues.h) scope each cue by role;
//   - the NegGrasp writer's explicit-negative filter (common/instructions) accepts a clause
//     only when it holds a cue;
//   - the cue finder (services/parser/negation_cues.h) checks that a prompt A holds none, and
//     that a negation the parser saw was not dropped.
//
//   for (const NegationCue& c : NegationCueTable()) ...  // "never" kNegator, "off" kKeepOff, ...
//   FirstNegationCue({"grasp", "the", "mug", "but", "avoid", "the", "handle"}) == "avoid"
//
// The table starts from the paper's scan list (Appendix "Datasets": avoid, not, never, without,
// do not, don't, except, refrain, away from) and adds the phrasings the parser handles. It is a
// vocabulary, not a grammar: which words a cue scopes over is the parser's business. (It lived
// in common/instructions, namespace instructions, until issue 19.)

#include <string>
#include <string_view>
#include <vector>

namespace negrasp::text {

// How a cue scopes (the rule parser's view).
enum class CueRole {
  kNegator,    // not, never, don't, under no circumstances: forward; "must not be ..." looks back.
  kAvoid,      // avoid, evade, dodge: forward.
  kNoContact,  // no contact (with), no fingers (on), zero contact: forward.
  kWithout,    // without: forward.
  kNeither,    // neither ... nor: forward.
  kExcept,     // except, other than, rather than, instead of: forward.
  kExceptAfterAny,  // "but" after anything / anywhere / any part: forward.
  kRefrain,         // refrain from: forward.
  kKeepOff,         // "off" after keep / stay / hands / fingers: forward, a place.
  kAwayFrom,        // away from, clear of: forward, a place.
  kLeaveAlone,      // leave ... alone: the words in the gap.
  kPredicate,       // untouched, forbidden, off-limits, a no-go: the part comes before.
  kExclusive,       // nothing else, no other part: every part but the ones named is off-limits.
  kRestrictive,     // only, solely, exclusively: the same, but a positive sentence may keep it.
  kLabelValue,      // "no", "none" as the value of a label ("Head: no."): the label is the part.
};

struct NegationCue {
  // Lower-case words separated by one space; "..." stands for a gap of up to eight words
  // ("leave ... alone").
  std::string phrase;
  CueRole role;
  // Non-empty: the phrase is a cue only within four words after one of these ("keep your
  // fingers off", "anything but"); alone it is an ordinary word ("take off", "but").
  std::vector<std::string> after_one_of;
  // True for cues of the paper's scan list (Appendix "Datasets").
  bool paper = false;
};

// Every cue, in no particular order (a reader takes the longest phrase matching at a word).
const std::vector<NegationCue>& NegationCueTable();

// Phrases that hold a cue word but negate nothing ("not only", "never mind", "it does not
// matter"): every reader skips them.
const std::vector<std::string>& NonNegatingPhrases();
// The number of words of the non-negating phrase at words[i], or 0.
size_t NonNegatingPhraseAt(const std::vector<std::string>& words, size_t i);

// True when the role says "do not touch" by itself (every role but kRestrictive, which a
// positive sentence such as "hold it by the handle only" may keep).
bool IsNegative(CueRole role);

// The first negative cue in `words` (lower-case words, contractions kept: "don't"), as its
// table phrase, or "" when none; a contraction of not the table lacks ("hadn't") counts too.
// kLabelValue cues are skipped: a bare "no" is a cue only right after a label's ":" or "-",
// which a word list no longer shows.
std::string FirstNegationCue(const std::vector<std::string>& words);

// The apostrophe-less spelling of a contraction of not, restored ("dont" -> "don't", "cant" ->
// "can't"); any other word unchanged.
std::string FoldContraction(std::string_view lower_word);

}  // namespace negrasp::text
