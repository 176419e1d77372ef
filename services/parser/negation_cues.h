#pragma once
// A word-boundary scan for negation cues in a sentence, used to check that a positive rewrite
// (prompt A) carries no avoidance clause any more, whichever backend wrote it.
//
//   FindNegationCue("Grasp the mug by the body.")           == ""
//   FindNegationCue("Grasp the mug but avoid the handle.")  == "avoid"
//
// The list starts from the paper's scan list (Appendix "Datasets": avoid, not, never, without,
// do not, don't, except, refrain, away from) and adds the parser's other avoidance expressions.
// It is a detector, not a parser: it does not say which part is forbidden.

#include <string>
#include <string_view>

namespace negrasp::parser {

// The first cue found (lower case, as listed), or "" when the text has none.
std::string FindNegationCue(std::string_view text);

}  // namespace negrasp::parser
