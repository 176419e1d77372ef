#pragma once
// One parse of one instruction by the rule grammar (rule_parser.h describes the grammar): the
// tokens, the part and object mentions the lexicon finds, every negation cue processed in text
// order (what it flags, what it strips), the grasp targets, and the rewrite into prompt A.
//
//   Analysis a(lexicon, "mug", "Grasp the mug by the body but never touch the handle.");
//   a.Run();
//   a.Forbidden();                      // {index of mug_handle}
//   a.Rewrite("mug", "");               // "Grasp the mug by the body."
//
// The methods live in four files: analysis.cc (mentions, flagging, reports, targets), scope.cc
// (where a clause, a scope or a label starts and ends), cue_processing.cc (what each kind of cue
// does) and rewrite.cc (prompt A). Single use, not thread-safe; RuleParser makes one per call.

#include <algorithm>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "services/parser/parse_result.h"
#include "services/parser/rules/cues.h"
#include "services/parser/rules/lexicon.h"
#include "services/parser/rules/tokenizer.h"

namespace negrasp::parser::rules {

struct Mention {
  size_t begin = 0;
  size_t end = 0;
  std::vector<int> parts;  // part indices named (several for "both ear cups").
  bool object = false;     // the object itself ("the mug").
  std::vector<int> alt;    // an object word that is also a part synonym ("pan").
};

class Analysis {
 public:
  Analysis(const CategoryLexicon& lex, std::string_view category, std::string_view text);

  // Finds and processes every cue, then the grasp targets.
  void Run();

  // Part indices flagged, in order of first flagging, targets removed.
  std::vector<int> Forbidden() const {
    std::vector<int> out;
    for (int p : flagged_) {
      if (std::find(targets_.begin(), targets_.end(), p) == targets_.end()) out.push_back(p);
    }
    return out;
  }
  const std::vector<int>& Targets() const { return targets_; }
  const std::vector<UnresolvedNegation>& UnresolvedNegations() const { return unresolved_; }
  // The part prompt A names when every clause was removed (an exclusive form's allowed part).
  int FallbackTarget() const { return fallback_target_; }
  // Unknown category: part keys in order of first mention.
  const std::vector<std::string>& DynamicKeys() const { return dyn_keys_; }
  const std::string& noun() const { return noun_; }

  // `fallback_part`: words for the part prompt A names when no clause is left ("" for none).
  std::string Rewrite(const std::string& display, const std::string& fallback_part) const;

 private:
  const std::vector<Phrase>& Phrases() const { return lex_.phrases; }
  const std::string& Lower(size_t i) const { return LowerAt(tokens_, i); }
  bool WordAt(size_t i, const char* w) const { return rules::WordAt(tokens_, i, w); }

  int DynamicIndex(const std::string& key) {
    auto it = std::find(dyn_keys_.begin(), dyn_keys_.end(), key);
    if (it != dyn_keys_.end()) return static_cast<int>(it - dyn_keys_.begin());
    dyn_keys_.push_back(key);
    return static_cast<int>(dyn_keys_.size() - 1);
  }

  void FindMentions();
  bool SideMentionAt(size_t i, Mention* m) const;
  void FillPartMention(size_t i, const Phrase& phrase, Mention* m);
  void ResolveSides(Mention* m, int group);
  bool IsLabelSeparator(size_t k) const { return rules::IsLabelSeparator(tokens_, k); }
  bool CueAt(size_t i, Cue* cue) const { return rules::CueAt(tokens_, i, cue); }
  size_t ScopeEnd(size_t s) const;
  bool CommaContinuesList(size_t comma) const;
  size_t ExtendBack(size_t b) const;
  size_t ExtendReason(size_t e) const;
  size_t ClauseEnd(size_t j) const;
  // Cue processing (rules/cue_processing.cc): one step per kind of cue.
  void ProcessCue(const Cue& cue);
  void ProcessLabelValue(const Cue& cue);
  void ProcessLeaveAlone(const Cue& cue);
  void ProcessForward(const Cue& cue);
  size_t FirstPartMentionIn(size_t s, size_t e) const;
  size_t FirstOutcomeIn(size_t s, size_t e) const;
  bool ForbidAllButExcepted(const Cue& cue, size_t s, size_t e);
  bool NamesTouching(size_t s, size_t e) const;
  bool FlagWithoutPartMention(const Cue& cue, const Cue& scoped, size_t s, size_t e,
                              bool no_outcome, size_t* strip_begin);
  bool FlagMentionsIn(size_t b, size_t e);
  bool ResolvePronoun(size_t before);
  int MainPart() const;
  bool FlagObjectPart(const Mention& object);
  std::vector<std::string> NounPhraseIn(size_t s, size_t e) const;
  bool CaptureNounPhrase(size_t s, size_t e);
  void Strip(size_t b, size_t e);
  std::string TextOf(size_t b, size_t e) const;
  void Unresolved(size_t b, size_t e, const char* reason, std::string part);
  // Reports the negation [b, e) whose scope [s, e) named no vocabulary part.
  void ReportUnresolved(size_t b, size_t s, size_t e);
  void ReportUnknownInList(size_t s, size_t e);
  size_t SentenceStart(size_t at) const;
  size_t LabelStart(size_t separator) const;
  size_t SkipLabel(size_t s) const;
  std::vector<int> PartsIn(size_t b, size_t e) const;
  std::vector<int> KeptPartsBefore(size_t at) const;
  bool ForbidAllBut(const std::vector<int>& allowed);
  void ProcessExclusive(const Cue& cue);
  void ProcessRestrictive(const Cue& cue);
  bool FlagLabelBefore(size_t at, size_t* label_begin);
  bool LookBack(const Cue& cue, size_t* strip_begin);
  bool IsTargetContext(const Mention& m) const;
  void ComputeTargets();
  // Rewrite steps (rules/rewrite.cc).
  using Sentence = std::vector<const Token*>;
  std::vector<bool> RemovedWithPunctuation() const;
  void TakePunctuation(size_t b, size_t e, std::vector<bool>* removed) const;
  std::string LabelPart(const Sentence& s) const;
  bool HadTerminal() const;
  void Flag(int part) {
    if (std::find(flagged_.begin(), flagged_.end(), part) == flagged_.end()) {
      flagged_.push_back(part);
    }
    cue_parts_.push_back(part);
  }

  const CategoryLexicon& lex_;
  std::vector<Token> tokens_;
  std::vector<Mention> mentions_;
  std::vector<bool> removed_;
  std::vector<std::pair<size_t, size_t>> spans_;
  std::vector<int> flagged_;
  std::vector<int> cue_parts_;  // parts flagged by the cue being processed.
  std::vector<int> targets_;
  std::vector<std::string> dyn_keys_;
  std::vector<std::vector<std::string>> object_phrases_;
  std::string noun_;
  size_t consumed_until_ = 0;
  std::vector<UnresolvedNegation> unresolved_;
  int fallback_target_ = -1;
};

}  // namespace negrasp::parser::rules
