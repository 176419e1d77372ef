#pragma once
// The closed word classes of the rule parser's grammar: grasp verbs, outcome words, the hand's
// own words, pronouns, determiners, clause connectives, fillers, and the words a removed
// negative clause takes with it. Each class is a set of lower-case words, built once.
//
//   In(GraspVerbs(), "grab") && In(OutcomeWords(), "spilling") && !In(HandWords(), "lid")
//
// Vocabulary only: which part a word names is the lexicon's business (rules/lexicon.h), and what
// a negation cue is comes from the shared table (common/text/negation_vocabulary.h).

#include <string>
#include <unordered_set>

namespace negrasp::parser::rules {

using WordSet = std::unordered_set<std::string>;
bool In(const WordSet& set, const std::string& w);

// Verbs that say where to grasp; a part right after one is a target.
const WordSet& GraspVerbs();
// Words that make a negated clause an outcome ("avoid dropping it", "without spilling").
const WordSet& OutcomeWords();
// The hand itself, never a part of the object: "with the thumb", "keep the palm off".
const WordSet& HandWords();
const WordSet& Pronouns();
// Words a removed negative clause takes with it when they stand right before its cue.
const WordSet& ExtensionWords();
// Connectives that end a negation's forward scope (a new clause starts).
const WordSet& ClauseConnectives();
// Words after "and" / "or" that start a new clause rather than continue a list.
bool StartsClause(const std::string& w);
const WordSet& Determiners();
// Words that carry no content of their own: a sentence of only these is dropped from prompt A.
const WordSet& Fillers();
// The base form of a grasp verb's -ing form that GraspVerbs() also lists ("gripping" -> "grip",
// "taking" -> "take"), or "" for any other word.
std::string GraspVerbBase(const std::string& ing_form);

}  // namespace negrasp::parser::rules
