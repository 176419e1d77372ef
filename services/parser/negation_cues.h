#pragma once
// A word-boundary scan for negation cues in a sentence, used to check that a positive rewrite
// (prompt A) carries no avoidance clause any more, whichever backend wrote it.
//
//   FindNegationCue("Grasp the mug by the body.")           == ""
//   FindNegationCue("Grasp the mug but avoid the handle.")  == "avoid"
//
// The cues are the negative phrases of the one shared table (common/text/
// negation_vocabulary.h), which the rule parser's recognisers and the NegGrasp writer read too.
// It is a detector, not a parser: it does not say which part is forbidden.

#include <string>
#include <string_view>

namespace negrasp::parser {

// The first cue in text order (its table phrase, e.g. "do not", "leave ... alone"), or "" when
// the text has none.
std::string FindNegationCue(std::string_view text);

}  // namespace negrasp::parser
