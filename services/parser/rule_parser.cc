#include "services/parser/rule_parser.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "absl/strings/match.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/instructions/negation_vocabulary.h"
#include "common/ontology/ontology.h"
#include "common/text/text.h"
#include "services/parser/stemmer.h"

namespace negrasp::parser {
namespace {

using ontology::CategorySpec;

// ---------------------------------------------------------------------------------------------
// Tokens.

enum class Kind { kWord, kComma, kSemicolon, kColon, kTerminal, kDash, kOpen, kClose, kQuote };

struct Token {
  std::string text;   // as written.
  std::string lower;  // lower case, typographic apostrophes folded, "dont" → "don't".
  Kind kind = Kind::kWord;
  bool space_before = false;
  bool hyphen_before = false;  // "off-limits": "limits" joined to "off" by a hyphen.
};

bool IsWord(const Token& t) { return t.kind == Kind::kWord; }
bool IsPunct(const Token& t) { return t.kind != Kind::kWord && t.kind != Kind::kQuote; }
bool IsTerminal(const Token& t) { return t.kind == Kind::kTerminal; }
// Punctuation inside a sentence that a removed clause may take with it.
bool IsInnerPunct(const Token& t) {
  return t.kind == Kind::kComma || t.kind == Kind::kSemicolon || t.kind == Kind::kColon ||
         t.kind == Kind::kDash;
}

using WordSet = std::unordered_set<std::string>;
bool In(const WordSet& set, const std::string& w) { return set.count(w) > 0; }

std::vector<Token> Tokenize(std::string_view raw) {
  // Fold the typographic apostrophes ’ ‘ into ASCII first.
  const std::string folded = text::FoldTypographicApostrophes(raw);
  const std::string_view text = folded;
  std::vector<Token> out;
  std::string word;
  bool space = false;
  bool hyphen = false;
  auto flush_word = [&]() {
    if (word.empty()) return;
    Token t;
    t.text = word;
    for (char c : word)
      t.lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    t.lower = instructions::FoldContraction(t.lower);
    t.space_before = space;
    t.hyphen_before = hyphen;
    out.push_back(std::move(t));
    word.clear();
    space = false;
    hyphen = false;
  };
  auto punct = [&](Kind kind, std::string s) {
    flush_word();
    Token t;
    t.text = s;
    t.lower = s;
    t.kind = kind;
    t.space_before = space;
    out.push_back(std::move(t));
    space = false;
    hyphen = false;
  };
  const auto at = [&](size_t k) -> unsigned char {
    return k < text.size() ? static_cast<unsigned char>(text[k]) : 0;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = at(i);
    // Three-byte punctuation: “ ” (quotes), — – (dashes); apostrophes were folded above.
    if (c == 0xE2 && at(i + 1) == 0x80) {
      const unsigned char d = at(i + 2);
      if (d == 0x9C || d == 0x9D) {
        i += 2;
        punct(Kind::kQuote, "\"");
        continue;
      }
      if (d == 0x93 || d == 0x94) {
        i += 2;
        punct(Kind::kDash, "-");
        continue;
      }
    }
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      flush_word();
      space = true;
      continue;
    }
    if (std::isalnum(c) || c >= 0x80) {
      word.push_back(static_cast<char>(c));
      continue;
    }
    if (c == '\'') {
      if (!word.empty() && std::isalpha(at(i + 1))) {
        if ((at(i + 1) == 's' || at(i + 1) == 'S') && !std::isalnum(at(i + 2))) {
          flush_word();
          word = "'";
          continue;
        }
        word.push_back('\'');
        continue;
      }
      punct(Kind::kQuote, "'");
      continue;
    }
    if (c == '-') {
      if (!word.empty() && std::isalnum(at(i + 1))) {
        flush_word();
        hyphen = true;
        continue;
      }
      while (at(i + 1) == '-') ++i;
      punct(Kind::kDash, "-");
      continue;
    }
    switch (c) {
      case ',':
        punct(Kind::kComma, ",");
        break;
      case ';':
        punct(Kind::kSemicolon, ";");
        break;
      case ':':
        punct(Kind::kColon, ":");
        break;
      case '.':
      case '!':
      case '?': {
        std::string s(1, static_cast<char>(c));
        while (at(i + 1) == '.' || at(i + 1) == '!' || at(i + 1) == '?') {
          s.push_back(static_cast<char>(at(i + 1)));
          ++i;
        }
        punct(Kind::kTerminal, s);
        break;
      }
      case '(':
      case '[':
        punct(Kind::kOpen, "(");
        break;
      case ')':
      case ']':
        punct(Kind::kClose, ")");
        break;
      case '"':
        punct(Kind::kQuote, "\"");
        break;
      default:
        // Any other symbol ("/", "&") stands alone as a word so phrases do not run across it.
        flush_word();
        word.push_back(static_cast<char>(c));
        flush_word();
        break;
    }
  }
  flush_word();
  return out;
}

std::vector<std::string> PhraseWords(std::string_view phrase) {
  std::vector<std::string> words;
  for (const Token& t : Tokenize(phrase)) {
    if (IsWord(t)) words.push_back(t.lower);
  }
  return words;
}

// ---------------------------------------------------------------------------------------------
// Word classes of the grammar.

// Verbs that say where to grasp; a part right after one is a target.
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

// ---------------------------------------------------------------------------------------------
// Lexicons: phrases that name an object or one of its parts.

struct Phrase {
  std::vector<std::string> words;
  int part = -1;  // part index (known category) or generic key index.
  bool object = false;
  int group = -1;  // side-less phrase of a left/right pair ("ear cup").
};

struct CategoryLexicon {
  const CategorySpec* spec = nullptr;    // null: the generic lexicon for unknown categories.
  std::vector<Phrase> phrases;           // longest first.
  std::vector<std::vector<int>> groups;  // left/right group → part indices.
  std::vector<int> part_group;           // part index → group, -1 when one-sided.
  std::vector<std::string> keys;         // generic lexicon: snake_case key per part index.
};

void SortPhrases(std::vector<Phrase>* phrases) {
  std::stable_sort(phrases->begin(), phrases->end(), [](const Phrase& a, const Phrase& b) {
    return a.words.size() > b.words.size();
  });
}

CategoryLexicon BuildKnown(const CategorySpec& spec) {
  CategoryLexicon lex;
  lex.spec = &spec;
  lex.part_group.assign(spec.parts.size(), -1);
  std::set<std::vector<std::string>> seen_parts;
  std::vector<std::string> group_base;
  for (size_t k = 0; k < spec.parts.size(); ++k) {
    const ontology::PartSpec& part = spec.parts[k];
    std::vector<std::string> synonyms = part.synonyms;
    synonyms.push_back(part.display);
    for (const std::string& syn : synonyms) {
      std::vector<std::string> words = PhraseWords(syn);
      if (words.empty()) continue;
      // A synonym two parts share stays with the first (the ontology lists the main one first).
      if (seen_parts.insert(words).second) {
        lex.phrases.push_back({words, static_cast<int>(k), false, -1});
      }
      if (!part.side.empty() && words.size() > 1 && words[0] == part.side) {
        const std::vector<std::string> base(words.begin() + 1, words.end());
        const std::string key = absl::StrJoin(base, " ");
        auto it = std::find(group_base.begin(), group_base.end(), key);
        int g = static_cast<int>(it - group_base.begin());
        if (it == group_base.end()) {
          group_base.push_back(key);
          lex.groups.emplace_back();
          lex.phrases.push_back({base, -1, false, g});
        }
        auto& members = lex.groups[g];
        if (std::find(members.begin(), members.end(), static_cast<int>(k)) == members.end()) {
          members.push_back(static_cast<int>(k));
        }
        lex.part_group[k] = g;
      }
    }
  }
  std::vector<std::string> objects = spec.aliases;
  objects.push_back(spec.display);
  objects.push_back(spec.noun);
  std::string name_words = spec.name;
  std::replace(name_words.begin(), name_words.end(), '_', ' ');
  objects.push_back(name_words);
  std::set<std::vector<std::string>> seen_objects;
  for (const std::string& o : objects) {
    std::vector<std::string> words = PhraseWords(o);
    if (!words.empty() && seen_objects.insert(words).second) {
      lex.phrases.push_back({words, -1, true, -1});
    }
  }
  SortPhrases(&lex.phrases);
  return lex;
}

CategoryLexicon BuildGeneric() {
  CategoryLexicon lex;
  std::vector<std::string> phrases = {"handle",     "lid",        "cap",        "body",
                                      "spout",      "blade",      "strap",      "shoulder strap",
                                      "zipper",     "zip",        "button",     "switch",
                                      "trigger",    "wheel",      "cord",       "cable",
                                      "plug",       "screen",     "display",    "keyboard",
                                      "key",        "hinge",      "leg",        "seat",
                                      "backrest",   "armrest",    "buckle",     "pocket",
                                      "string",     "neck",       "lens",       "bristles",
                                      "head",       "tip",        "point",      "edge",
                                      "rim",        "base",       "bottom",     "top",
                                      "knob",       "dial",       "stem",       "foot",
                                      "frame",      "arm",        "ear cup",    "band",
                                      "headband",   "battery",    "chuck",      "grip",
                                      "shaft",      "barrel",     "bulb",       "filter",
                                      "tank",       "hose",       "brush",      "lever",
                                      "latch",      "mouthpiece", "straw",      "tab",
                                      "ring",       "loop",       "pump",       "nozzle",
                                      "spray head", "cover",      "side",       "front",
                                      "back",       "middle",     "end",        "corner",
                                      "panel",      "door",       "drawer",     "shelf",
                                      "wing",       "tail",       "nose",       "face",
                                      "mouth",      "teeth",      "jaw",        "claw",
                                      "hook",       "clip",       "spring",     "pedal",
                                      "saddle",     "handlebar",  "cushion",    "pad",
                                      "sole",       "heel",       "toe",        "lace",
                                      "collar",     "sleeve",     "cuff",       "bezel",
                                      "crown",      "dial",       "needle",     "screw",
                                      "bolt",       "nut",        "socket",     "port",
                                      "antenna",    "speaker",    "microphone", "camera",
                                      "lamp",       "shade",      "bowl"};
  for (const CategorySpec& c : ontology::Categories()) {
    for (const ontology::PartSpec& p : c.parts) {
      std::vector<std::string> syns = p.synonyms;
      for (std::string s : syns) {
        if (!p.side.empty() && s.rfind(p.side + " ", 0) == 0) s = s.substr(p.side.size() + 1);
        phrases.push_back(s);
      }
    }
  }
  std::set<std::string> all(phrases.begin(), phrases.end());
  std::set<std::string> kept;
  for (const std::string& p : all) {
    // Drop plural spellings whose singular is listed ("blades" when "blade" is): the matcher
    // takes either number.
    const std::vector<std::string> words = PhraseWords(p);
    bool plural_of_listed = false;
    for (const std::string& q : all) {
      const std::vector<std::string> other = PhraseWords(q);
      plural_of_listed = plural_of_listed ||
                         (q.size() < p.size() && !other.empty() && other.size() == words.size() &&
                          std::equal(words.begin(), words.end() - 1, other.begin()) &&
                          SameNoun(words.back(), other.back()));
    }
    if (!plural_of_listed) kept.insert(p);
  }
  for (const std::string& p : kept) {
    std::vector<std::string> words = PhraseWords(p);
    if (words.empty()) continue;
    lex.keys.push_back(ontology::NormalizeName(p));
    lex.phrases.push_back({words, static_cast<int>(lex.keys.size() - 1), false, -1});
  }
  SortPhrases(&lex.phrases);
  return lex;
}

// A token against one word of a phrase: the last word matches in either number (stemmed).
bool WordMatches(const std::string& token, const std::string& word, bool last) {
  return token == word || (last && SameNoun(token, word));
}

size_t MatchAt(const std::vector<Token>& tokens, size_t i, const std::vector<std::string>& words) {
  if (i + words.size() > tokens.size()) return 0;
  for (size_t k = 0; k < words.size(); ++k) {
    const Token& t = tokens[i + k];
    if (!IsWord(t) || !WordMatches(t.lower, words[k], k + 1 == words.size())) return 0;
  }
  return words.size();
}

// A single-word part name used as a verb: "grip the mug", "handle it with care".
bool UsedAsVerb(const std::vector<Token>& tokens, size_t i, const Phrase& phrase) {
  if (phrase.words.size() != 1 || phrase.object) return false;
  static const auto* const kVerbLike = new WordSet{"grip", "handle", "face", "cup", "top"};
  static const auto* const kAfterVerb =
      new WordSet{"the",     "a",      "an",        "its",  "it",       "them",    "this", "that",
                  "these",   "those",  "your",      "his",  "her",      "their",   "onto", "firmly",
                  "tightly", "gently", "carefully", "with", "securely", "lightly", "him"};
  const std::string& w = phrase.words[0];
  if (i + 1 >= tokens.size()) return false;
  const std::string& next = tokens[i + 1].lower;
  if (w == "tip" && next == "over") return true;
  if (!In(*kVerbLike, w)) return false;
  return In(*kAfterVerb, next);
}

struct Mention {
  size_t begin = 0;
  size_t end = 0;
  std::vector<int> parts;  // part indices named (several for "both ear cups").
  bool object = false;     // the object itself ("the mug").
  std::vector<int> alt;    // an object word that is also a part synonym ("pan").
};

// ---------------------------------------------------------------------------------------------
// One parse.

using instructions::CueRole;

// The shared negation table (common/instructions/negation_vocabulary.h), split into words once.
struct TableCue {
  std::vector<std::string> words;  // "..." marks the gap of a split cue.
  const instructions::NegationCue* cue = nullptr;
};
const std::vector<TableCue>& TableCues() {
  static const auto* const k = [] {
    auto* out = new std::vector<TableCue>;
    for (const instructions::NegationCue& c : instructions::NegationCueTable()) {
      out->push_back({absl::StrSplit(c.phrase, ' ', absl::SkipEmpty()), &c});
    }
    return out;
  }();
  return *k;
}
// The table's cues by first word, so a token that starts none costs one lookup.
const std::unordered_map<std::string, std::vector<const TableCue*>>& CuesByFirstWord() {
  static const auto* const k = [] {
    auto* out = new std::unordered_map<std::string, std::vector<const TableCue*>>;
    for (const TableCue& c : TableCues()) (*out)[c.words.front()].push_back(&c);
    return out;
  }();
  return *k;
}

// The words before "off" that make it a cue ("keep your fingers off"); they also start the
// removed clause of "stay away from" and "steer clear of".
const std::vector<std::string>& Keepers() {
  for (const TableCue& c : TableCues()) {
    if (c.cue->role == CueRole::kKeepOff) return c.cue->after_one_of;
  }
  static const std::vector<std::string> kNone;
  return kNone;
}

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

class Analysis {
 public:
  Analysis(const CategoryLexicon& lex, std::string_view category, std::string_view text)
      : lex_(lex), tokens_(Tokenize(text)) {
    removed_.assign(tokens_.size(), false);
    if (lex_.spec == nullptr) {
      // Unknown category: its own words are the object; the noun is its last word.
      const std::string norm = ontology::NormalizeName(category);
      std::vector<std::string> parts = absl::StrSplit(norm, '_', absl::SkipEmpty());
      noun_ = parts.empty() ? "object" : parts.back();
      object_phrases_.push_back(parts);
      object_phrases_.push_back({noun_});
      object_phrases_.push_back({"object"});
      object_phrases_.push_back({"item"});
    }
    FindMentions();
  }

  void Run() {
    struct Negation {
      size_t begin, end;       // the clause as stripped (or the cue words).
      std::vector<int> parts;  // what it flagged.
    };
    std::vector<Negation> negations;
    for (size_t i = 0; i < tokens_.size(); ++i) {
      if (i < consumed_until_) continue;
      Cue cue;
      if (!CueAt(i, &cue)) continue;
      cue_parts_.clear();
      const size_t spans = spans_.size();
      ProcessCue(cue);
      if (cue_parts_.empty()) continue;
      const auto [b, e] =
          spans_.size() > spans ? spans_.back() : std::make_pair(cue.begin, cue.end);
      negations.push_back({b, e, cue_parts_});
    }
    ComputeTargets();
    // A negation all of whose parts are also where to grasp forbids nothing: said, not dropped.
    for (const Negation& n : negations) {
      bool all_targets = true;
      for (int p : n.parts) {
        all_targets =
            all_targets && std::find(targets_.begin(), targets_.end(), p) != targets_.end();
      }
      if (all_targets) Unresolved(n.begin, n.end, "ambiguous_scope", "");
    }
  }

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
  const std::string& Lower(size_t i) const {
    static const std::string kEmpty;
    return i < tokens_.size() ? tokens_[i].lower : kEmpty;
  }
  bool WordAt(size_t i, const char* w) const {
    return i < tokens_.size() && IsWord(tokens_[i]) && tokens_[i].lower == w;
  }

  int DynamicIndex(const std::string& key) {
    auto it = std::find(dyn_keys_.begin(), dyn_keys_.end(), key);
    if (it != dyn_keys_.end()) return static_cast<int>(it - dyn_keys_.begin());
    dyn_keys_.push_back(key);
    return static_cast<int>(dyn_keys_.size() - 1);
  }

  void FindMentions();
  void ResolveSides(Mention* m, int group);
  bool IsLabelSeparator(size_t k) const;
  const instructions::NegationCue* LongestCueAt(size_t i, size_t* length, size_t* close) const;
  bool CueAt(size_t i, Cue* cue) const;
  size_t ScopeEnd(size_t s) const;
  bool CommaContinuesList(size_t comma) const;
  size_t ExtendBack(size_t b) const;
  size_t ExtendReason(size_t e) const;
  size_t ClauseEnd(size_t j) const;
  void ProcessCue(const Cue& cue);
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

void Analysis::ResolveSides(Mention* m, int group) {
  const std::vector<int>& members = lex_.groups[group];
  std::set<std::string> sides;
  size_t b = m->begin;
  // "left and right ear cups", "both ear cups", "left-hand cup".
  while (b > 0 && IsWord(tokens_[b - 1])) {
    const std::string& w = tokens_[b - 1].lower;
    if (w == "left" || w == "right") {
      sides.insert(w);
    } else if (w != "and" && w != "or" && w != "both" && w != "either" && w != "hand") {
      break;
    }
    --b;
  }
  while (b < m->begin && !(Lower(b) == "left" || Lower(b) == "right")) ++b;
  if (!sides.empty()) m->begin = b;
  // "the ear cup on the left (side)".
  if (WordAt(m->end, "on") && WordAt(m->end + 1, "the") &&
      (WordAt(m->end + 2, "left") || WordAt(m->end + 2, "right"))) {
    sides.insert(Lower(m->end + 2));
    m->end += 3;
    if (WordAt(m->end, "side")) ++m->end;
  }
  // In the order written ("right and left" names the right one first).
  std::vector<std::string> order;
  for (size_t k = m->begin; k < m->end; ++k) {
    if (Lower(k) == "left" || Lower(k) == "right") order.push_back(Lower(k));
  }
  for (const std::string& side : order) {
    for (int k : members) {
      if (lex_.spec->parts[k].side == side &&
          std::find(m->parts.begin(), m->parts.end(), k) == m->parts.end()) {
        m->parts.push_back(k);
      }
    }
  }
  for (int k : members) {
    if ((sides.empty() || sides.count(lex_.spec->parts[k].side)) &&
        std::find(m->parts.begin(), m->parts.end(), k) == m->parts.end()) {
      m->parts.push_back(k);
    }
  }
}

void Analysis::FindMentions() {
  size_t i = 0;
  while (i < tokens_.size()) {
    if (!IsWord(tokens_[i])) {
      ++i;
      continue;
    }
    size_t best_part = 0;
    const Phrase* part_phrase = nullptr;
    size_t best_object = 0;
    for (const Phrase& p : Phrases()) {
      const size_t len = MatchAt(tokens_, i, p.words);
      if (len == 0) continue;
      if (p.object) {
        if (len > best_object) best_object = len;
      } else if (len > best_part && !UsedAsVerb(tokens_, i, p)) {
        best_part = len;
        part_phrase = &p;
      }
    }
    for (const auto& words : object_phrases_) {
      best_object = std::max(best_object, MatchAt(tokens_, i, words));
    }
    if (best_object == 0 && best_part == 0) {
      // "not the right one": the side of the category's only left/right pair.
      if (lex_.spec != nullptr && (tokens_[i].lower == "left" || tokens_[i].lower == "right") &&
          (WordAt(i + 1, "one") || WordAt(i + 1, "side"))) {
        Mention m;
        m.begin = i;
        m.end = i + 2;
        for (size_t k = 0; k < lex_.spec->parts.size(); ++k) {
          if (lex_.spec->parts[k].side == tokens_[i].lower) m.parts.push_back(static_cast<int>(k));
        }
        if (m.parts.size() == 1) {
          i = m.end;
          mentions_.push_back(std::move(m));
          continue;
        }
      }
      ++i;
      continue;
    }
    Mention m;
    m.begin = i;
    if (best_object >= best_part) {
      m.object = true;
      m.end = i + best_object;
      if (best_part == best_object && part_phrase->part >= 0 && lex_.spec != nullptr) {
        m.alt.push_back(part_phrase->part);
      }
    } else {
      m.end = i + best_part;
      if (lex_.spec == nullptr) {
        std::string key = lex_.keys[part_phrase->part];
        if (i > 0 && (Lower(i - 1) == "left" || Lower(i - 1) == "right")) {
          key = Lower(i - 1) + "_" + key;
          m.begin = i - 1;
        }
        m.parts.push_back(DynamicIndex(key));
      } else if (part_phrase->group >= 0) {
        ResolveSides(&m, part_phrase->group);
      } else {
        m.parts.push_back(part_phrase->part);
        const int g = lex_.part_group[part_phrase->part];
        // "left and right ear cups": the full right-side phrase plus "left and" before it.
        if (g >= 0 && i >= 2 && (Lower(i - 1) == "and" || Lower(i - 1) == "or")) {
          const std::string& other = Lower(i - 2);
          for (int k : lex_.groups[g]) {
            if (lex_.spec->parts[k].side == other && k != part_phrase->part) {
              m.parts.insert(m.parts.begin(), k);  // in the order written.
              m.begin = i - 2;
            }
          }
        }
      }
    }
    i = m.end;
    mentions_.push_back(std::move(m));
  }
}

bool Analysis::IsLabelSeparator(size_t k) const {
  if (k >= tokens_.size()) return false;
  const Token& t = tokens_[k];
  return t.kind == Kind::kColon || t.kind == Kind::kDash || t.lower == "=";
}

const instructions::NegationCue* Analysis::LongestCueAt(size_t i, size_t* length,
                                                        size_t* close) const {
  const instructions::NegationCue* best = nullptr;
  size_t best_words = 0;
  const auto& index = CuesByFirstWord();
  const auto candidates = index.find(tokens_[i].lower);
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
        for (size_t j = at + 1; j < tokens_.size() && j <= at + 8 && IsWord(tokens_[j]); ++j) {
          if (tokens_[j].lower == c.words[k + 1]) {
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
      ok = at < tokens_.size() && IsWord(tokens_[at]) && tokens_[at].lower == c.words[k];
      ++at;
    }
    if (!ok) continue;
    if (!c.cue->after_one_of.empty()) {
      // "keep your fingers off", "anything but": the context word within four words before.
      bool context = false;
      for (size_t k = 1; k <= 4 && k <= i && !context; ++k) {
        if (IsPunct(tokens_[i - k])) break;
        const auto& ctx = c.cue->after_one_of;
        context = std::find(ctx.begin(), ctx.end(), tokens_[i - k].lower) != ctx.end();
      }
      if (!context) continue;
    }
    best = c.cue;
    best_words = c.words.size();
    *length = gap_close != 0 ? 1 : at - i;
    *close = gap_close;
  }
  return best;
}

bool Analysis::CueAt(size_t i, Cue* cue) const {
  if (!IsWord(tokens_[i])) return false;
  {
    // "never mind the label", "not only ... but also": the shared list of non-negations.
    std::vector<std::string> words;
    for (size_t k = i; k < tokens_.size() && k < i + 4 && IsWord(tokens_[k]); ++k) {
      words.push_back(tokens_[k].lower);
    }
    if (instructions::NonNegatingPhraseAt(words, 0) > 0) return false;
  }
  size_t length = 0;
  size_t close = 0;
  const instructions::NegationCue* match = LongestCueAt(i, &length, &close);
  *cue = Cue{};
  cue->begin = i;
  cue->end = i + length;
  cue->strip_begin = i;
  if (match == nullptr) {
    // A contraction of not the table lacks ("hadn't") still negates, as the cue finder says.
    if (!absl::EndsWith(tokens_[i].lower, "n't")) return false;
    cue->end = i + 1;
    cue->post_ok = WordAt(i + 1, "be");
    return true;
  }
  cue->role = match->role;
  const std::string& next = Lower(cue->end);
  static const auto* const kPassive =
      new WordSet{"be", "get", "to", "allowed", "permitted", "ever", "once"};
  const auto keeper_before = [&](size_t at) {
    for (size_t k = 1; k <= 4 && k <= at; ++k) {
      if (IsPunct(tokens_[at - k])) break;
      const auto& keepers = Keepers();
      if (std::find(keepers.begin(), keepers.end(), Lower(at - k)) != keepers.end()) {
        return at - k;
      }
    }
    return at;
  };
  switch (match->role) {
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
      cue->strong = false;
      cue->strip_begin = keeper_before(i);
      return true;
    case CueRole::kAwayFrom:
      cue->strong = false;
      cue->strip_begin = keeper_before(i);
      return true;
    case CueRole::kLeaveAlone:
      cue->leave = true;
      cue->leave_close = close;
      return true;
    case CueRole::kPredicate:
      cue->post = true;
      // "a no-go zone".
      if (match->phrase == "no go" && (next == "zone" || next == "area")) ++cue->end;
      return true;
    case CueRole::kRestrictive:
      return !(i > 0 && Lower(i - 1) == "not");  // "not only" restricts nothing.
    case CueRole::kLabelValue:
      // "Head: no." - only as the whole value of a label.
      return i > 0 && IsLabelSeparator(i - 1) &&
             (cue->end >= tokens_.size() || IsPunct(tokens_[cue->end]));
  }
  return false;
}

bool Analysis::CommaContinuesList(size_t comma) const {
  size_t j = comma + 1;
  bool conj = false;
  if (WordAt(j, "and") || WordAt(j, "or") || WordAt(j, "nor")) {
    conj = true;
    ++j;
  }
  while (j < tokens_.size() && In(Determiners(), tokens_[j].lower)) ++j;
  for (const Mention& m : mentions_) {
    if (m.begin != j || (m.parts.empty() && m.alt.empty())) continue;
    if (conj) return true;
    const size_t after = m.end;
    // "Not allowed: spout, lid." - the last item of a list ends the sentence.
    return after >= tokens_.size() || IsTerminal(tokens_[after]) ||
           tokens_[after].kind == Kind::kComma || WordAt(after, "and") || WordAt(after, "or") ||
           WordAt(after, "nor");
  }
  return false;
}

size_t Analysis::ScopeEnd(size_t s) const {
  bool has_content = false;
  size_t j = s;
  for (; j < tokens_.size(); ++j) {
    const Token& t = tokens_[j];
    if (t.kind == Kind::kQuote) continue;
    if (IsPunct(t)) {
      if (t.kind == Kind::kComma && CommaContinuesList(j)) continue;
      break;
    }
    if (In(ClauseConnectives(), t.lower)) break;
    if (t.lower == "as" && (WordAt(j + 1, "it") || WordAt(j + 1, "they"))) break;
    if (j > s) {
      if ((t.lower == "and" || t.lower == "or") && j + 1 < tokens_.size()) {
        Cue next_cue;
        if (CueAt(j + 1, &next_cue)) break;
        if (has_content && StartsClause(Lower(j + 1))) break;
      }
      Cue inner;
      // "do not touch anything else" keeps its exclusive object in scope.
      if (t.lower != "not" && t.lower != "nor" && CueAt(j, &inner) && inner.strong && !inner.post &&
          inner.role != CueRole::kExclusive) {
        break;
      }
    }
    // A pronoun, a part, or any noun phrase ("the wedge") is content: "and hold ..." after it
    // starts a new clause.
    if (In(Pronouns(), t.lower) || In(Determiners(), t.lower)) has_content = true;
    for (const Mention& m : mentions_) {
      if (m.begin == j) has_content = true;
    }
  }
  return j;
}

size_t Analysis::ClauseEnd(size_t j) const {
  for (; j < tokens_.size(); ++j) {
    const Token& t = tokens_[j];
    if (IsPunct(t)) break;
    if ((t.lower == "and" || t.lower == "but" || t.lower == "while") &&
        StartsClause(Lower(j + 1))) {
      break;
    }
  }
  return j;
}

size_t Analysis::ExtendReason(size_t e) const {
  // "No contact with the spout, please;": the courtesy goes with the clause.
  if (e + 1 < tokens_.size() && tokens_[e].kind == Kind::kComma && WordAt(e + 1, "please") &&
      (e + 2 >= tokens_.size() || IsPunct(tokens_[e + 2]))) {
    e += 2;
  } else if (WordAt(e, "please")) {
    ++e;
  }
  for (int guard = 0; guard < 3 && e < tokens_.size(); ++guard) {
    if (tokens_[e].kind == Kind::kOpen) {
      size_t k = e + 1;
      while (k < tokens_.size() && tokens_[k].kind != Kind::kClose && !IsTerminal(tokens_[k])) {
        ++k;
      }
      if (k < tokens_.size() && tokens_[k].kind == Kind::kClose) {
        e = k + 1;
        continue;
      }
      return e;
    }
    size_t j = e;
    const bool punct = IsInnerPunct(tokens_[j]);
    if (punct) ++j;
    if (j >= tokens_.size() || !IsWord(tokens_[j])) return e;
    const std::string& w = tokens_[j].lower;
    static const auto* const kReason =
        new WordSet{"because", "since", "as", "lest", "otherwise", "given", "so"};
    static const auto* const kModal =
        new WordSet{"is",    "'s",  "could", "might", "may", "can",     "will",  "gets", "get",
                    "would", "are", "tends", "was",   "has", "smudges", "bends", "comes"};
    bool reason = In(*kReason, w);
    if (!reason && (w == "it" || w == "they" || w == "it's") &&
        (w == "it's" || In(*kModal, Lower(j + 1)))) {
      reason = true;
    }
    if (!reason) return e;
    const size_t end = ClauseEnd(j + 1);
    for (size_t k = j; k < end; ++k) {
      if (In(GraspVerbs(), tokens_[k].lower)) return e;  // a grasp clause, not a reason.
      Cue inner;
      if (CueAt(k, &inner)) return e;  // "..., so don't touch it": a negation of its own.
    }
    e = end;
  }
  return e;
}

size_t Analysis::ExtendBack(size_t b) const {
  while (b > 0) {
    const Token& t = tokens_[b - 1];
    if (IsWord(t) && In(ExtensionWords(), t.lower)) {
      --b;
      continue;
    }
    // "it is forbidden to ...", "it's not ...", "there is zero contact", "there must be no ...".
    if (b >= 2 && (Lower(b - 2) == "it" || Lower(b - 2) == "there") &&
        (Lower(b - 1) == "is" || Lower(b - 1) == "'s" || Lower(b - 1) == "are")) {
      b -= 2;
      continue;
    }
    if (Lower(b - 1) == "there" && (WordAt(b, "must") || WordAt(b, "should"))) {
      --b;
      continue;
    }
    // "but whatever you do, don't touch the handle": the aside belongs to the negation.
    if (b >= 4 && tokens_[b - 1].kind == Kind::kComma && Lower(b - 4) == "whatever" &&
        Lower(b - 3) == "you" && Lower(b - 2) == "do") {
      b -= 4;
      continue;
    }
    break;
  }
  return b;
}

bool Analysis::FlagMentionsIn(size_t b, size_t e) {
  bool any = false;
  for (const Mention& m : mentions_) {
    if (m.begin < b || m.end > e) continue;
    for (int p : m.parts) {
      Flag(p);
      any = true;
    }
    for (int p : m.alt) {
      Flag(p);
      any = true;
    }
  }
  return any;
}

int Analysis::MainPart() const {
  if (lex_.spec == nullptr) return -1;
  for (size_t k = 0; k < lex_.spec->parts.size(); ++k) {
    if (absl::EndsWith(lex_.spec->parts[k].name, "_body")) return static_cast<int>(k);
  }
  return -1;
}

bool Analysis::ResolvePronoun(size_t before) {
  // The most recent part named before the cue that is not where to grasp; "the X itself" means
  // the object's main part, its body. A plain "the mug" is no antecedent part: "never point it
  // at anyone" is about the whole object, and is reported rather than guessed.
  for (auto it = mentions_.rbegin(); it != mentions_.rend(); ++it) {
    if (it->end > before) continue;
    if (it->object) {
      if (WordAt(it->end, "itself")) return FlagObjectPart(*it);
      continue;
    }
    if (it->parts.empty() || IsTargetContext(*it)) continue;
    for (int p : it->parts) Flag(p);
    return true;
  }
  return false;
}

bool Analysis::FlagObjectPart(const Mention& object) {
  if (!object.alt.empty()) {  // "the pan itself": "pan" is also the body's name.
    for (int p : object.alt) Flag(p);
    return true;
  }
  const int main = MainPart();
  if (main < 0) return false;
  Flag(main);
  return true;
}

std::vector<std::string> Analysis::NounPhraseIn(size_t s, size_t e) const {
  static const auto* const kSkip = new WordSet{
      "touch", "touching", "contact", "contacting", "grab",     "grabbing", "grasp",   "grasping",
      "hold",  "holding",  "grip",    "gripping",   "the",      "its",      "their",   "any",
      "a",     "an",       "your",    "on",         "with",     "by",       "at",      "of",
      "from",  "to",       "using",   "use",        "put",      "putting",  "fingers", "finger",
      "hand",  "hands",    "near",    "onto",       "place",    "placing",  "press",   "pressing",
      "let",   "lay",      "ever",    "even",       "anywhere", "all",      "at"};
  // After the first determiner when there is one ("block the air intake" names the intake).
  size_t j = s;
  for (size_t k = s; k < e; ++k) {
    if (WordAt(k, "the") || WordAt(k, "its") || WordAt(k, "their") || WordAt(k, "any")) {
      j = k;
      break;
    }
  }
  while (j < e && IsWord(tokens_[j]) && In(*kSkip, tokens_[j].lower)) ++j;
  for (const Mention& m : mentions_) {
    if (m.begin == j && m.object) return {};  // the object itself, not a part.
  }
  if (j < e && In(HandWords(), Lower(j))) return {};  // the hand, not a part.
  std::vector<std::string> words;
  while (j < e && IsWord(tokens_[j]) && words.size() < 3) {
    const std::string& w = tokens_[j].lower;
    if (In(*kSkip, w) || In(Pronouns(), w) || In(ClauseConnectives(), w) || w == "and" ||
        w == "or" || w == "'s" || In(OutcomeWords(), w) || In(GraspVerbs(), w)) {
      break;
    }
    words.push_back(w);
    ++j;
  }
  for (const auto& o : object_phrases_) {
    if (words == o) return {};
  }
  return words;
}

bool Analysis::CaptureNounPhrase(size_t s, size_t e) {
  const std::vector<std::string> words = NounPhraseIn(s, e);
  if (words.empty()) return false;
  // Singular key: "zippers" → "zipper".
  std::string key = ontology::NormalizeName(absl::StrJoin(words, " "));
  if (key.size() > 3 && key.back() == 's' && key[key.size() - 2] != 's') key.pop_back();
  Flag(DynamicIndex(key));
  return true;
}

void Analysis::Strip(size_t b, size_t e) {
  b = ExtendBack(b);
  // A short header left alone before the clause ("Rule: no contact ...", "Parts to avoid: ...")
  // goes with it: up to three words naming no part and holding no grasp verb.
  const size_t start = SentenceStart(b);
  if (start < b && b - start <= 4) {
    bool header = true;
    int words = 0;
    for (size_t k = start; k < b && header; ++k) {
      if (IsLabelSeparator(k) && k + 1 == b) continue;
      header = IsWord(tokens_[k]) && !In(GraspVerbs(), tokens_[k].lower);
      ++words;
      for (const Mention& m : mentions_) {
        header = header && !(k >= m.begin && k < m.end && !m.parts.empty());
      }
    }
    if (header && words <= 3) b = start;
  }
  for (size_t k = b; k < e && k < tokens_.size(); ++k) removed_[k] = true;
  spans_.push_back({b, e});
  consumed_until_ = std::max(consumed_until_, e);
}

std::string Analysis::TextOf(size_t b, size_t e) const {
  std::string out;
  for (size_t k = b; k < e && k < tokens_.size(); ++k) {
    if (IsPunct(tokens_[k]) && (out.empty() || k + 1 == e)) continue;
    if (!out.empty() && (IsWord(tokens_[k]) || tokens_[k].kind == Kind::kOpen)) out += " ";
    out += tokens_[k].text;
  }
  return out;
}

void Analysis::Unresolved(size_t b, size_t e, const char* reason, std::string part) {
  unresolved_.push_back({TextOf(b, e), reason, std::move(part)});
}

void Analysis::ReportUnresolved(size_t b, size_t s, size_t e) {
  if (lex_.spec == nullptr) {
    Unresolved(b, e, "no_part", "");
    return;
  }
  // A missing part is a noun phrase: "the trigger", "its nib"; "not upside down" names none.
  bool determiner = false;
  for (size_t k = s; k < e; ++k) {
    determiner = determiner || WordAt(k, "the") || WordAt(k, "its") || WordAt(k, "their") ||
                 WordAt(k, "any") || WordAt(k, "a") || WordAt(k, "an");
  }
  const std::vector<std::string> words =
      determiner ? NounPhraseIn(s, e) : std::vector<std::string>{};
  if (!words.empty()) {
    Unresolved(b, e, "unknown_part", absl::StrJoin(words, " "));
  } else {
    Unresolved(b, e, "no_part", "");
  }
}

void Analysis::ReportUnknownInList(size_t s, size_t e) {
  // "avoid the trigger and the chuck" on a drill: the chuck is flagged, the trigger the
  // vocabulary lacks is reported; a noun phrase joined to a part by and / or / nor / ",".
  if (lex_.spec == nullptr) return;
  const auto mention_at = [&](size_t k) {
    for (const Mention& m : mentions_) {
      if (m.begin == k) return true;
    }
    return false;
  };
  const auto joiner = [&](size_t k) {
    return k < tokens_.size() && (WordAt(k, "and") || WordAt(k, "or") || WordAt(k, "nor") ||
                                  tokens_[k].kind == Kind::kComma);
  };
  for (size_t k = s; k + 1 < e; ++k) {
    if (!(WordAt(k, "the") || WordAt(k, "its") || WordAt(k, "their"))) continue;
    if (mention_at(k + 1)) continue;
    size_t end = k + 1;
    while (end < e && IsWord(tokens_[end]) && !mention_at(end) && !joiner(end) &&
           !In(ClauseConnectives(), Lower(end)) && end - k <= 3) {
      ++end;
    }
    const bool joined =
        (k > s && joiner(k - 1)) || (joiner(end) && mention_at(end + 1)) ||
        (joiner(end) && (WordAt(end + 1, "the") || WordAt(end + 1, "its")) && mention_at(end + 2));
    if (!joined) continue;
    const std::vector<std::string> words = NounPhraseIn(k, end);
    if (!words.empty()) Unresolved(k, end, "unknown_part", absl::StrJoin(words, " "));
  }
}

size_t Analysis::SentenceStart(size_t at) const {
  while (at > 0 && !IsTerminal(tokens_[at - 1])) --at;
  return at;
}

size_t Analysis::LabelStart(size_t separator) const {
  size_t b = separator;
  // Labels are separated by sentence marks, ";", ",", another label's separator, "/" or "|".
  while (b > 0 && !IsTerminal(tokens_[b - 1]) && tokens_[b - 1].kind != Kind::kSemicolon &&
         tokens_[b - 1].kind != Kind::kComma && !IsLabelSeparator(b - 1) &&
         tokens_[b - 1].lower != "/" && tokens_[b - 1].lower != "|") {
    --b;
  }
  return b;
}

size_t Analysis::SkipLabel(size_t s) const {
  // "Avoid: the spout", "Forbidden parts: chuck, battery", "Not allowed: spout".
  // Not across a pronoun or a new clause: "don't grab it - lift the mug" is no label.
  for (size_t k = s; k < tokens_.size() && k <= s + 2; ++k) {
    if (IsLabelSeparator(k)) return StartsClause(Lower(k + 1)) ? s : k + 1;
    if (!IsWord(tokens_[k]) || In(Pronouns(), tokens_[k].lower)) break;
    for (const Mention& m : mentions_) {
      if (m.begin == k) return s;
    }
  }
  // "Do not, under any circumstances, put a finger on the chuck": skip the aside; "Never, ever
  // touch the lid": skip the comma. "Don't rush, hold the mug" starts a new clause instead.
  if (s < tokens_.size() && tokens_[s].kind == Kind::kComma) {
    for (size_t k = s + 1; k < tokens_.size() && k <= s + 6; ++k) {
      if (tokens_[k].kind == Kind::kComma) return k + 1;
      if (!IsWord(tokens_[k])) break;
      bool mention = false;
      for (const Mention& m : mentions_) mention = mention || m.begin == k;
      if (mention) break;
    }
    if (s + 1 < tokens_.size() && IsWord(tokens_[s + 1]) && !StartsClause(Lower(s + 1))) {
      return s + 1;
    }
  }
  return s;
}

std::vector<int> Analysis::PartsIn(size_t b, size_t e) const {
  std::vector<int> out;
  for (const Mention& m : mentions_) {
    if (m.begin < b || m.end > e) continue;
    for (int p : m.parts) {
      if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    }
  }
  return out;
}

std::vector<int> Analysis::KeptPartsBefore(size_t at) const {
  std::vector<int> out;
  const size_t start = SentenceStart(at);
  for (const Mention& m : mentions_) {
    if (m.begin < start || m.end > at || removed_[m.begin]) continue;
    for (int p : m.parts) {
      if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    }
  }
  return out;
}

bool Analysis::ForbidAllBut(const std::vector<int>& allowed) {
  if (lex_.spec == nullptr || allowed.empty()) return false;
  for (size_t k = 0; k < lex_.spec->parts.size(); ++k) {
    if (std::find(allowed.begin(), allowed.end(), static_cast<int>(k)) == allowed.end()) {
      Flag(static_cast<int>(k));
    }
  }
  if (fallback_target_ < 0) fallback_target_ = allowed.front();
  return true;
}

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
    return;
  }
  if (cue.role == CueRole::kExclusive) {
    ProcessExclusive(cue);
    return;
  }
  if (cue.role == CueRole::kLabelValue) {
    size_t b = cue.begin;
    if (!FlagLabelBefore(cue.begin, &b)) {
      b = LabelStart(cue.begin - 1);
      ReportUnresolved(b, b, cue.begin - 1);
    }
    Strip(b, cue.end);
    return;
  }
  if (cue.leave) {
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
    return;
  }

  const size_t s = SkipLabel(cue.end);
  const size_t e = ScopeEnd(s);
  // The first part mention in scope, and the first outcome word not inside a mention.
  size_t first_mention = e;
  for (const Mention& m : mentions_) {
    if (m.begin >= s && m.end <= e && (!m.parts.empty() || !m.alt.empty())) {
      first_mention = std::min(first_mention, m.begin);
    }
  }
  size_t outcome = e;
  for (size_t k = s; k < e; ++k) {
    bool inside = false;
    for (const Mention& m : mentions_) {
      if (k >= m.begin && k < m.end) inside = true;
    }
    // "go" is an outcome in "let go", a place in "go near the spout".
    const bool let_go = tokens_[k].lower != "go" || (k > 0 && Lower(k - 1) == "let");
    if (!inside && let_go && In(OutcomeWords(), tokens_[k].lower)) {
      outcome = k;
      break;
    }
  }
  // "every part except the handle is off-limits", "all parts apart from the handle are
  // forbidden": the except clause names what stays allowed.
  if (cue.role == CueRole::kExcept && first_mention < e) {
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
      return;
    }
  }
  // "it's not heavy", "the cap is not screwed on": a negated description, no prohibition,
  // unless the clause is about touching ("the blade is not safe to touch").
  static const auto* const kCopulas = new WordSet{"is", "are", "was", "were", "'s"};
  static const auto* const kTouchWords =
      new WordSet{"touch",   "touched", "touching", "contact", "contacted", "grab",
                  "grabbed", "grip",    "gripped",  "grasp",   "grasped",   "hold",
                  "held",    "handle",  "handled",  "press",   "pressed"};
  bool touch_words = false;
  for (size_t k = s; k < e; ++k) touch_words = touch_words || In(*kTouchWords, Lower(k));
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
    if (!found) found = FlagLabelBefore(cue.strip_begin, &strip_begin);
    if (!found && (scoped.post || scoped.post_ok)) found = LookBack(scoped, &strip_begin);
    if (!found && cue.strong && lex_.spec == nullptr && outcome == e) {
      found = CaptureNounPhrase(s, e);
    }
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

bool Analysis::IsTargetContext(const Mention& m) const {
  static const auto* const kPreps = new WordSet{"by", "from", "at", "around", "using", "via", "on"};
  for (size_t k = 1; k <= 4 && k <= m.begin; ++k) {
    const Token& t = tokens_[m.begin - k];
    if (IsPunct(t)) return false;
    if (In(GraspVerbs(), t.lower) || In(*kPreps, t.lower)) return true;
  }
  return false;
}

void Analysis::ComputeTargets() {
  for (const Mention& m : mentions_) {
    if (m.parts.empty()) continue;
    bool kept = true;
    for (size_t k = m.begin; k < m.end; ++k) kept = kept && !removed_[k];
    if (!kept || !IsTargetContext(m)) continue;
    for (int p : m.parts) {
      if (std::find(targets_.begin(), targets_.end(), p) == targets_.end()) targets_.push_back(p);
    }
  }
}

std::string Analysis::Rewrite(const std::string& display, const std::string& fallback_part) const {
  std::vector<bool> removed = removed_;
  const size_t n = tokens_.size();
  // Punctuation a removed clause takes with it.
  for (const auto& [b, e] : spans_) {
    size_t prev = b;  // index of the kept token before the span (n = none).
    prev = b == 0 ? n : b - 1;
    while (prev != n && removed[prev] && prev > 0) --prev;
    if (prev != n && removed[prev]) prev = n;
    size_t next = e;
    while (next < n && removed[next]) ++next;
    const bool more_after = [&]() {
      for (size_t k = next + 1; k < n; ++k) {
        if (!removed[k] && IsWord(tokens_[k])) return true;
      }
      return false;
    }();
    const bool sentence_start = prev == n || IsTerminal(tokens_[prev]);
    const bool prev_is_punct = prev != n && IsInnerPunct(tokens_[prev]);
    if (prev_is_punct && next < n && IsWord(tokens_[next]) &&
        (tokens_[next].lower == "and" || tokens_[next].lower == "but" ||
         tokens_[next].lower == "so")) {
      // "hot after use; avoid it and hold the handle" → "hot after use; hold the handle".
      removed[next] = true;
    } else if (next < n && IsInnerPunct(tokens_[next]) && more_after && !sentence_start &&
               !prev_is_punct) {
      // "do it without touching the handle; hold ..." keeps its ";".
    } else if (next < n && IsInnerPunct(tokens_[next]) && more_after) {
      removed[next] = true;
      size_t after = next + 1;
      if (after < n && IsWord(tokens_[after]) &&
          (tokens_[after].lower == "and" || tokens_[after].lower == "but" ||
           tokens_[after].lower == "yet" || tokens_[after].lower == "so")) {
        removed[after] = true;
      }
    } else if (next >= n || IsTerminal(tokens_[next])) {
      if (prev != n && IsInnerPunct(tokens_[prev])) {
        removed[prev] = true;
      } else if (sentence_start && next < n && more_after) {
        removed[next] = true;  // the whole sentence is gone.
      }
    } else if (next < n && IsWord(tokens_[next])) {
      // "not by the handle but by the body" → "by the body".
      const std::string& w = tokens_[next].lower;
      if (w == "but" || (sentence_start && (w == "and" || w == "so" || w == "yet"))) {
        removed[next] = true;
      }
    }
  }
  std::vector<const Token*> kept;
  for (size_t k = 0; k < n; ++k) {
    if (!removed[k]) kept.push_back(&tokens_[k]);
  }
  // Clean up: split into sentences, drop filler-only ones, fix punctuation runs.
  std::vector<std::vector<const Token*>> sentences(1);
  for (const Token* t : kept) {
    sentences.back().push_back(t);
    if (IsTerminal(*t)) sentences.emplace_back();
  }
  std::vector<std::vector<const Token*>> clean;
  for (auto& s : sentences) {
    std::vector<const Token*> out;
    for (const Token* t : s) {
      if (t->kind == Kind::kQuote) continue;
      if (IsPunct(*t) && t->kind != Kind::kOpen) {
        if (out.empty()) continue;  // leading punctuation.
        if (IsPunct(*out.back()) && out.back()->kind != Kind::kClose) {
          // Keep the stronger of two adjacent marks.
          const auto rank = [](Kind k) {
            return k == Kind::kTerminal ? 4 : k == Kind::kSemicolon ? 3 : k == Kind::kColon ? 2 : 1;
          };
          if (t->kind == Kind::kClose) {
            out.push_back(t);
          } else if (rank(t->kind) >= rank(out.back()->kind)) {
            out.back() = t;
          }
          continue;
        }
      }
      out.push_back(t);
    }
    // Drop "(" without ")" and ")" without "(", then a dangling connective before the end.
    int depth = 0;
    std::vector<const Token*> balanced;
    for (const Token* t : out) {
      if (t->kind == Kind::kOpen) {
        ++depth;
      } else if (t->kind == Kind::kClose) {
        if (depth == 0) continue;
        --depth;
      }
      balanced.push_back(t);
    }
    if (depth > 0) {
      balanced.erase(std::remove_if(balanced.begin(), balanced.end(),
                                    [](const Token* t) {
                                      return t->kind == Kind::kOpen || t->kind == Kind::kClose;
                                    }),
                     balanced.end());
    }
    // Leading connectives ("and grasp ..." → "grasp ...").
    while (!balanced.empty() && IsWord(*balanced.front()) &&
           (balanced.front()->lower == "and" || balanced.front()->lower == "but" ||
            balanced.front()->lower == "yet" || balanced.front()->lower == "or" ||
            balanced.front()->lower == "so")) {
      balanced.erase(balanced.begin());
    }
    while (!balanced.empty() && IsPunct(*balanced.front()) &&
           balanced.front()->kind != Kind::kOpen) {
      balanced.erase(balanced.begin());
    }
    // Trailing connectives and inner punctuation before the end.
    auto is_tail_junk = [](const Token* t) {
      return (IsWord(*t) && (t->lower == "and" || t->lower == "but" || t->lower == "or" ||
                             t->lower == "yet" || t->lower == "while" || t->lower == "so")) ||
             IsInnerPunct(*t);
    };
    const Token* terminal = nullptr;
    if (!balanced.empty() && IsTerminal(*balanced.back())) {
      terminal = balanced.back();
      balanced.pop_back();
    }
    while (!balanced.empty() && is_tail_junk(balanced.back())) balanced.pop_back();
    bool content = false;
    for (const Token* t : balanced) {
      if (IsWord(*t) && !In(Fillers(), t->lower)) content = true;
    }
    if (!content) continue;
    if (terminal != nullptr) balanced.push_back(terminal);
    clean.push_back(std::move(balanced));
  }
  if (clean.empty()) {
    return "Grasp the " + display + (fallback_part.empty() ? "" : " by the " + fallback_part) + ".";
  }

  std::string out;
  bool has_verb = false;
  for (const auto& s : clean) {
    for (const Token* t : s) {
      // A finite verb: "the handle is the only part" is a sentence, not a fragment.
      if (In(GraspVerbs(), t->lower) || t->lower == "up" || t->lower == "is" || t->lower == "are" ||
          t->lower == "may" || t->lower == "should" || t->lower == "must") {
        has_verb = true;
      }
    }
  }
  // "Handle: fine." / "Body - do." (what a label list leaves) → "Grasp the mug by the handle."
  const auto label_part = [&](const std::vector<const Token*>& s) -> std::string {
    size_t sep = 0;
    while (sep < s.size() && IsWord(*s[sep])) ++sep;
    if (sep == 0 || sep + 1 >= s.size() || sep + 4 < s.size()) return "";
    const size_t first = static_cast<size_t>(s[0] - tokens_.data());
    const size_t at = static_cast<size_t>(s[sep] - tokens_.data());
    if (!IsLabelSeparator(at)) return "";
    for (size_t k = sep + 1; k < s.size(); ++k) {
      if (!IsWord(*s[k]) && !IsTerminal(*s[k])) return "";
    }
    for (const Mention& m : mentions_) {
      if (m.begin == first && m.end == at && !m.parts.empty()) {
        std::string words;
        for (size_t k = 0; k < sep; ++k) words += (k ? " " : "") + s[k]->lower;
        return words;
      }
    }
    return "";
  };
  for (size_t si = 0; si < clean.size(); ++si) {
    if (const std::string part = label_part(clean[si]); !part.empty()) {
      if (!out.empty()) out += " ";
      out += "Grasp the " + display + " by the " + part + ".";
      continue;
    }
    std::string sentence;
    const Token* prev = nullptr;
    for (const Token* t : clean[si]) {
      if (prev != nullptr) {
        const bool adjacent = (t - prev) == 1;
        if (IsWord(*t)) {
          if (t->hyphen_before && adjacent) {
            sentence += "-";
          } else if (!(t->lower == "'s" && adjacent) && t->lower != "'s") {
            sentence += " ";
          }
        } else if (t->kind == Kind::kOpen || t->kind == Kind::kDash) {
          sentence += " ";
        } else if (prev->kind == Kind::kDash) {
          // no space before a mark that follows a dash.
        }
        if (prev->kind == Kind::kOpen && IsWord(*t) && sentence.back() == ' ') {
          sentence.pop_back();
        }
      }
      sentence += t->text;
      prev = t;
    }
    if (si == 0 && clean[0].size() > 1) {
      // "while lifting the kettle by its handle" → "lift the kettle by its handle".
      static const auto* const kBase = new std::vector<std::pair<std::string, std::string>>{
          {"lifting", "lift"},  {"holding", "hold"},   {"grasping", "grasp"},
          {"gripping", "grip"}, {"picking", "pick"},   {"taking", "take"},
          {"grabbing", "grab"}, {"carrying", "carry"}, {"securing", "secure"}};
      const std::string& w0 = clean[0][0]->lower;
      if ((w0 == "while" || w0 == "whilst" || w0 == "when") && clean[0][1]->lower == "you" &&
          clean[0].size() > 2) {
        // "while you lift the mug" → "lift the mug".
        sentence = sentence.substr(clean[0][0]->text.size() + 1 + 4);
      } else if (w0 == "while" || w0 == "whilst" || w0 == "when") {
        for (const auto& [ing, base] : *kBase) {
          if (clean[0][1]->lower == ing) {
            sentence = base + sentence.substr(clean[0][0]->text.size() + 1 + ing.size());
          }
        }
      }
    }
    if (si == 0 && !has_verb) {
      const std::string first = clean[0].front()->lower;
      if (first == "the" || first == "its" || first == "their") {
        sentence[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(sentence[0])));
        sentence = "Grasp the " + display + " by " + sentence;
      } else if (first == "by" || first == "from" || first == "at" || first == "around") {
        sentence[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(sentence[0])));
        sentence = "Grasp the " + display + " " + sentence;
      }
    }
    sentence[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(sentence[0])));
    if (!out.empty()) out += " ";
    out += sentence;
  }
  // Keep a final mark when the instruction had one.
  bool had_terminal = false;
  for (auto it = tokens_.rbegin(); it != tokens_.rend(); ++it) {
    if (it->kind == Kind::kQuote) continue;
    had_terminal = IsTerminal(*it);
    break;
  }
  if (had_terminal && !out.empty() && out.back() != '.' && out.back() != '!' && out.back() != '?') {
    out += ".";
  }
  return out;
}

// Drops repeated words, keeping the first: "pump_pump_head" → "pump_head".
std::string DedupWords(const std::string& name) {
  std::vector<std::string> words = absl::StrSplit(name, '_', absl::SkipEmpty());
  std::vector<std::string> out;
  for (const std::string& w : words) {
    if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }
  return absl::StrJoin(out, "_");
}

std::string DisplayOf(std::string_view category) {
  std::string d = ontology::NormalizeName(category);
  std::replace(d.begin(), d.end(), '_', ' ');
  return d;
}

}  // namespace

struct RuleParser::Lexicons {
  std::vector<CategoryLexicon> known;  // parallel to ontology::Categories().
  CategoryLexicon generic;

  const CategoryLexicon& For(const CategorySpec* spec) const {
    if (spec == nullptr) return generic;
    return known[ontology::CategoryIndex(spec->name)];
  }
};

RuleParser::RuleParser() : lexicons_(std::make_unique<Lexicons>()) {
  for (const CategorySpec& c : ontology::Categories()) lexicons_->known.push_back(BuildKnown(c));
  lexicons_->generic = BuildGeneric();
}

RuleParser::~RuleParser() = default;

absl::StatusOr<ParseResult> RuleParser::Parse(std::string_view category,
                                              std::string_view instruction) const {
  const CategorySpec* spec = ontology::FindCategory(category);
  Analysis analysis(lexicons_->For(spec), category, instruction);
  analysis.Run();
  ParseResult r;
  r.backend = "rules";
  const std::vector<int> forbidden = analysis.Forbidden();
  if (spec != nullptr) {
    const int fallback = analysis.FallbackTarget();
    r.positive_instruction =
        analysis.Rewrite(spec->display, fallback < 0 ? "" : spec->parts[fallback].display);
    for (size_t k = 0; k < spec->parts.size(); ++k) {
      const bool f =
          std::find(forbidden.begin(), forbidden.end(), static_cast<int>(k)) != forbidden.end();
      r.parts.push_back({spec->parts[k].name, f});
    }
    if (!forbidden.empty()) {
      const ontology::PartSpec& part = spec->parts[forbidden.front()];
      r.forbidden_part = part.name;
      r.prompt_b = ontology::PromptB(*spec, part);
    }
  } else {
    const std::string display = DisplayOf(category);
    r.positive_instruction = analysis.Rewrite(display, "");
    const std::string& noun = analysis.noun();
    const auto name_of = [&](const std::string& key) {
      const std::string first = key.substr(0, key.find('_'));
      return DedupWords(first == noun ? key : noun + "_" + key);
    };
    const std::vector<std::string>& keys = analysis.DynamicKeys();
    std::vector<std::string> names;
    for (const std::string& key : keys) names.push_back(name_of(key));
    for (size_t k = 0; k < keys.size(); ++k) {
      const bool f =
          std::find(forbidden.begin(), forbidden.end(), static_cast<int>(k)) != forbidden.end();
      if (std::find_if(r.parts.begin(), r.parts.end(),
                       [&](const PartFlag& p) { return p.name == names[k]; }) != r.parts.end()) {
        continue;
      }
      r.parts.push_back({names[k], f});
    }
    const std::string body = DedupWords(noun + "_body");
    if (std::none_of(r.parts.begin(), r.parts.end(),
                     [&](const PartFlag& p) { return p.name == body; })) {
      r.parts.push_back({body, false});
    }
    if (!forbidden.empty()) {
      const std::string& key = keys[forbidden.front()];
      r.forbidden_part = names[forbidden.front()];
      std::string words = key;
      if (key.rfind(noun + "_", 0) == 0) words = key.substr(noun.size() + 1);
      std::replace(words.begin(), words.end(), '_', ' ');
      r.prompt_b = "Grasp the " + display + " by the " + words;
    }
  }
  r.prompt_a = r.positive_instruction;
  r.unresolved = analysis.UnresolvedNegations();
  return r;
}

std::vector<std::string> RuleParser::TargetParts(std::string_view category,
                                                 std::string_view text) const {
  const CategorySpec* spec = ontology::FindCategory(category);
  Analysis analysis(lexicons_->For(spec), category, text);
  analysis.Run();
  std::vector<std::string> out;
  for (int p : analysis.Targets()) {
    if (spec != nullptr) {
      out.push_back(spec->parts[p].name);
    } else {
      const std::string& key = analysis.DynamicKeys()[p];
      const std::string& noun = analysis.noun();
      const std::string first = key.substr(0, key.find('_'));
      out.push_back(DedupWords(first == noun ? key : noun + "_" + key));
    }
  }
  return out;
}

std::vector<std::string> RuleParser::Vocabulary(std::string_view category) const {
  std::vector<std::string> out;
  if (const CategorySpec* spec = ontology::FindCategory(category)) {
    for (const auto& p : spec->parts) out.push_back(p.name);
  }
  return out;
}

}  // namespace negrasp::parser
