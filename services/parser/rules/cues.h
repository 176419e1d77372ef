#pragma once
// Cue recognisers: where a negation cue of the shared table (common/text/
// negation_vocabulary.h) starts in a token sequence, how many words it spans, and how it scopes.
//
//   std::vector<Token> t = Tokenize("keep your fingers off the spout");
//   Cue cue;
//   CueAt(t, 3, &cue);  // true: "off" after the keeper "keep"; strip_begin 0, strong false
//
// The table's phrases are matched word for word ("..." spans a gap of up to eight words with no
// punctuation), the longest at a word wins, a context-bound cue ("off", "but") needs its context
// word within four words before, and the shared non-negating phrases ("not only", "never mind")
// are no cue. A contraction of not the table lacks ("hadn't") is a negator too.

#include <string>
#include <unordered_map>
#include <vector>

#include "common/text/negation_vocabulary.h"
#include "services/parser/rules/tokenizer.h"

namespace negrasp::parser::rules {

using text::CueRole;

struct Cue {
  size_t begin = 0;        // first cue word.
  size_t end = 0;          // one past the last cue word; the forward scope starts here.
  size_t strip_begin = 0;  // where the removed clause starts (before "keep your fingers").
  CueRole role = CueRole::kNegator;
  bool strong = true;      // a negation proper; false for spatial cues ("away from", "off").
  bool post = false;       // post-positioned: "off-limits", "untouched", "forbidden".
  bool post_ok = false;    // may look back: "must not be touched", "should see no contact".
  bool leave = false;      // "leave ... alone": scope is [end, alone_index).
  size_t leave_close = 0;  // index of "alone" / "untouched".
};

// The table's cues by first word, so a token that starts none costs one lookup.
struct TableCue {
  std::vector<std::string> words;  // "..." marks the gap of a split cue.
  const text::NegationCue* cue = nullptr;
};
const std::unordered_map<std::string, std::vector<const TableCue*>>& CuesByFirstWord();

// The words before "off" that make it a cue ("keep your fingers off"); they also start the
// removed clause of "stay away from" and "steer clear of".
const std::vector<std::string>& Keepers();

// A label's separator: ":", a dash or "=" ("Blade: forbidden", "Handle - no").
bool IsLabelSeparator(const std::vector<Token>& tokens, size_t k);

// The longest table cue at tokens[i] (its length in tokens in *length, the closing word of a
// gapped cue in *close), or null.
const text::NegationCue* LongestCueAt(const std::vector<Token>& tokens, size_t i, size_t* length,
                                      size_t* close);

// True when a cue starts at tokens[i]; fills *cue with its extent and scoping.
bool CueAt(const std::vector<Token>& tokens, size_t i, Cue* cue);

}  // namespace negrasp::parser::rules
