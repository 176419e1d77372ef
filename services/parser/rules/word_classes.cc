#include "services/parser/rules/word_classes.h"

#include <string_view>

namespace negrasp::parser::rules {

bool In(const WordSet& set, const std::string& w) { return set.count(w) > 0; }

const WordSet& GraspVerbs() {
  static const auto* const k = new WordSet{
      "grasp",    "grab",     "grip",       "hold",    "pick",    "lift",      "take",
      "seize",    "carry",    "raise",      "clutch",  "clasp",   "pinch",     "support",
      "cradle",   "use",      "wrap",       "get",     "pass",    "move",      "bring",
      "catch",    "pull",     "hang",       "secure",  "acquire", "snag",      "grasping",
      "grabbing", "gripping", "holding",    "lifting", "taking",  "picking",   "carrying",
      "securing", "fetch",    "retrieve",   "collect", "execute", "perform",   "establish",
      "cupping",  "pinching", "supporting", "raising", "seizing", "clutching", "grasps"};
  return *k;
}

// Words that make a negated clause an outcome ("avoid dropping it", "without spilling").
const WordSet& OutcomeWords() {
  static const auto* const k = new WordSet{
      "drop",     "dropping",  "drops",    "dropped",  "spill",     "spilling",   "spills",
      "slip",     "slipping",  "slips",    "break",    "breaking",  "damage",     "damaging",
      "crush",    "crushing",  "tip",      "tipping",  "scratch",   "scratching", "hurt",
      "hurting",  "injure",    "injuring", "injury",   "cut",       "cutting",    "bend",
      "bending",  "dent",      "denting",  "shake",    "shaking",   "tilt",       "tilting",
      "knock",    "knocking",  "fall",     "falling",  "leak",      "leaking",    "smudge",
      "smudging", "burn",      "burning",  "pour",     "pouring",   "stain",      "staining",
      "lose",     "losing",    "rush",     "rushing",  "hesitate",  "splash",     "splashing",
      "squash",   "squashing", "wobble",   "mess",     "tear",      "tearing",    "crack",
      "cracking", "smear",     "smearing", "harm",     "harming",   "topple",     "toppling",
      "scald",    "scalding",  "chip",     "chipping", "go",        "hard",       "tight",
      "tightly",  "fast",      "quickly",  "force",    "forcing",   "roughly",    "too",
      "much",     "forget",    "worry",    "squeeze",  "squeezing", "wake",       "rotate",
      "rotating", "open",      "opening",  "loosen",   "loosening", "unscrew",    "spin"};
  return *k;
}

// The hand itself, never a part of the object: "with the thumb", "keep the palm off".
const WordSet& HandWords() {
  static const auto* const k = new WordSet{
      "finger", "fingers", "fingertip", "fingertips", "hand",   "hands",   "palm", "palms",
      "thumb",  "thumbs",  "knuckle",   "knuckles",   "digits", "gripper", "robot"};
  return *k;
}

const WordSet& Pronouns() {
  static const auto* const k = new WordSet{"it", "them", "that", "this", "those", "these"};
  return *k;
}

// Words a removed negative clause takes with it when they stand right before its cue.
const WordSet& ExtensionWords() {
  static const auto* const k = new WordSet{
      "but",       "and",      "yet",       "while",      "whilst",   "though",  "although",
      "so",        "just",     "please",    "kindly",     "you",      "we",      "i",
      "i'd",       "like",     "must",      "should",     "shall",    "may",     "will",
      "would",     "can",      "could",     "do",         "does",     "did",     "to",
      "be",        "being",    "always",    "absolutely", "strictly", "really",  "definitely",
      "certainly", "careful",  "carefully", "sure",       "make",     "making",  "take",
      "taking",    "care",     "try",       "trying",     "remember", "also",    "as",
      "in",        "order",    "that",      "want",       "ask",      "need",    "well",
      "stay",      "staying",  "stays",     "keep",       "keeping",  "keeps",   "steer",
      "steering",  "your",     "the",       "every",      "each",     "any",     "a",
      "single",    "one",      "of",        "my",         "fingers",  "finger",  "hand",
      "hands",     "palm",     "thumb",     "fingertips", "digits",   "because", "since",
      "ensure",    "ensuring", "at",        "all",        "times",    "let",     "lay",
      "put",       "place",    "robot",     "gripper",    "with"};
  return *k;
}

// Connectives that end a negation's forward scope (a new clause starts).
const WordSet& ClauseConnectives() {
  static const auto* const k =
      new WordSet{"but",   "while", "whereas", "whilst", "when",   "though", "although", "because",
                  "since", "so",    "instead", "then",   "unless", "if",     "yet",      "lest"};
  return *k;
}

// Words after "and" / "or" that start a new clause rather than continue a list.
bool StartsClause(const std::string& w) {
  static const auto* const k =
      new WordSet{"then", "you", "instead", "just",   "simply", "please", "make",   "try", "be",
                  "go",   "do",  "feel",    "always", "also",   "only",   "rather", "i"};
  return In(GraspVerbs(), w) || In(*k, w);
}

const WordSet& Determiners() {
  static const auto* const k = new WordSet{"the",  "its",  "their", "his", "her",  "either", "any",
                                           "that", "this", "a",     "an",  "both", "your"};
  return *k;
}

const WordSet& Fillers() {
  static const auto* const k = new WordSet{
      "also", "and",  "but",  "please", "okay",      "ok",         "instead",     "then",
      "so",   "just", "now",  "listen", "important", "task",       "instruction", "note",
      "yet",  "or",   "well", "kindly", "entirely",  "completely", "at",          "all"};
  return *k;
}

namespace {

bool IsVowel(char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; }

// The -ing form of a verb by the spelling rules of English: a silent final e goes ("take" ->
// "taking"), a one-syllable verb ending consonant-vowel-consonant doubles its last letter ("grip"
// -> "gripping"), any other verb adds "ing" ("carry" -> "carrying").
std::string IngForm(std::string_view verb) {
  std::string base(verb);
  const size_t n = base.size();
  if (n >= 2 && base[n - 1] == 'e' && base[n - 2] != 'e') return base.substr(0, n - 1) + "ing";
  int vowel_groups = 0;
  for (size_t k = 0; k < n; ++k) {
    vowel_groups += IsVowel(base[k]) && (k == 0 || !IsVowel(base[k - 1]));
  }
  const char last = n > 0 ? base[n - 1] : '\0';
  if (n >= 3 && vowel_groups == 1 && !IsVowel(last) && last != 'w' && last != 'x' && last != 'y' &&
      IsVowel(base[n - 2]) && !IsVowel(base[n - 3])) {
    return base + last + "ing";
  }
  return base + "ing";
}

}  // namespace

std::string GraspVerbBase(const std::string& ing_form) {
  if (ing_form.size() <= 3 || ing_form.compare(ing_form.size() - 3, 3, "ing") != 0 ||
      !In(GraspVerbs(), ing_form)) {
    return "";
  }
  for (const std::string& verb : GraspVerbs()) {
    if (verb != ing_form && IngForm(verb) == ing_form) return verb;
  }
  return "";
}

}  // namespace negrasp::parser::rules
