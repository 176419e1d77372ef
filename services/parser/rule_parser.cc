#include "services/parser/rule_parser.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <unordered_set>

#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/ontology/ontology.h"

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

std::string FoldContraction(const std::string& w) {
  static const auto* const kMap = new std::vector<std::pair<std::string, std::string>>{
      {"dont", "don't"},         {"doesnt", "doesn't"}, {"didnt", "didn't"},
      {"shouldnt", "shouldn't"}, {"mustnt", "mustn't"}, {"isnt", "isn't"},
      {"wont", "won't"},         {"cant", "can't"},     {"arent", "aren't"}};
  for (const auto& [from, to] : *kMap) {
    if (w == from) return to;
  }
  return w;
}

std::vector<Token> Tokenize(std::string_view raw) {
  // Fold the typographic apostrophes ’ ‘ into ASCII first.
  std::string folded;
  folded.reserve(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    if (static_cast<unsigned char>(raw[i]) == 0xE2 && i + 2 < raw.size() &&
        static_cast<unsigned char>(raw[i + 1]) == 0x80 &&
        (static_cast<unsigned char>(raw[i + 2]) == 0x99 ||
         static_cast<unsigned char>(raw[i + 2]) == 0x98)) {
      folded.push_back('\'');
      i += 2;
    } else {
      folded.push_back(raw[i]);
    }
  }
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
    t.lower = FoldContraction(t.lower);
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
    // Drop plural spellings whose singular is listed ("blades" when "blade" is).
    if (p.size() > 1 && p.back() == 's' && all.count(p.substr(0, p.size() - 1))) continue;
    if (p.size() > 2 && p.substr(p.size() - 2) == "es" && all.count(p.substr(0, p.size() - 2))) {
      continue;
    }
    kept.insert(p);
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

// Plural-tolerant comparison of a token with the last word of a phrase.
bool WordMatches(const std::string& token, const std::string& word, bool last) {
  if (token == word) return true;
  if (!last) return false;
  if (token == word + "s" || token == word + "es") return true;
  if (word.size() > 1 && word.back() == 's' && token == word.substr(0, word.size() - 1)) {
    return true;
  }
  if (word.size() > 1 && word.back() == 'y' && token == word.substr(0, word.size() - 1) + "ies") {
    return true;
  }
  return false;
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

struct Cue {
  size_t begin = 0;        // first cue word.
  size_t end = 0;          // one past the last cue word; the forward scope starts here.
  size_t strip_begin = 0;  // where the removed clause starts (before "keep your fingers").
  bool strong = true;      // a negation proper; false for spatial cues ("away from", "off").
  bool post = false;       // post-positioned: "off-limits", "untouched", "forbidden".
  bool post_ok = false;    // may look back: "must not be touched".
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
    for (size_t i = 0; i < tokens_.size(); ++i) {
      if (i < consumed_until_) continue;
      Cue cue;
      if (!CueAt(i, &cue)) continue;
      ProcessCue(cue);
    }
    ComputeTargets();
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
  // Unknown category: part keys in order of first mention.
  const std::vector<std::string>& DynamicKeys() const { return dyn_keys_; }
  const std::string& noun() const { return noun_; }

  std::string Rewrite(const std::string& display) const;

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
  bool CueAt(size_t i, Cue* cue) const;
  size_t ScopeEnd(size_t s) const;
  bool CommaContinuesList(size_t comma) const;
  size_t ExtendBack(size_t b) const;
  size_t ExtendReason(size_t e) const;
  size_t ClauseEnd(size_t j) const;
  void ProcessCue(const Cue& cue);
  bool FlagMentionsIn(size_t b, size_t e);
  bool ResolvePronoun(size_t before);
  bool CaptureNounPhrase(size_t s, size_t e);
  void Strip(size_t b, size_t e);
  bool IsTargetContext(const Mention& m) const;
  void ComputeTargets();
  void Flag(int part) {
    if (std::find(flagged_.begin(), flagged_.end(), part) == flagged_.end()) {
      flagged_.push_back(part);
    }
  }

  const CategoryLexicon& lex_;
  std::vector<Token> tokens_;
  std::vector<Mention> mentions_;
  std::vector<bool> removed_;
  std::vector<std::pair<size_t, size_t>> spans_;
  std::vector<int> flagged_;
  std::vector<int> targets_;
  std::vector<std::string> dyn_keys_;
  std::vector<std::vector<std::string>> object_phrases_;
  std::string noun_;
  size_t consumed_until_ = 0;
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

bool Analysis::CueAt(size_t i, Cue* cue) const {
  if (!IsWord(tokens_[i])) return false;
  const std::string& w = tokens_[i].lower;
  const std::string& next = Lower(i + 1);
  *cue = Cue{};
  cue->begin = i;
  cue->end = i + 1;
  cue->strip_begin = i;
  static const auto* const kNot =
      new WordSet{"don't", "doesn't", "didn't",   "shouldn't", "mustn't", "cannot",
                  "can't", "won't",   "wouldn't", "isn't",     "aren't",  "couldn't"};
  static const auto* const kPassive =
      new WordSet{"be", "get", "to", "allowed", "permitted", "ever", "once"};
  static const auto* const kNoWhat = new WordSet{
      "contact",  "touching", "touch",    "fingers", "finger", "hands",    "hand",       "grip",
      "gripping", "grasping", "grabbing", "holding", "part",   "pressure", "contacting", "one"};
  static const auto* const kKeepers =
      new WordSet{"keep",  "keeping", "keeps", "stay",   "staying", "stays",
                  "hands", "fingers", "hand",  "finger", "steer",   "steering"};
  if (w == "avoid" || w == "avoiding" || w == "avoids" || w == "avoided" || w == "avoidance" ||
      w == "evade" || w == "evading" || w == "dodge" || w == "dodging" || w == "shun") {
    if (next == "of") cue->end = i + 2;
    return true;
  }
  if (w == "never" || w == "not" || In(*kNot, w)) {
    if (w == "not" && (next == "only" || next == "just")) return false;
    cue->post_ok = In(*kPassive, next);
    if (w == "not" && i > 0 && (Lower(i - 1) == "do" || Lower(i - 1) == "does")) {
      cue->strip_begin = i - 1;
    }
    return true;
  }
  if (w == "no") {
    if (next == "go") {  // "a no-go (zone)".
      cue->post = true;
      cue->end = i + 2;
      if (WordAt(i + 2, "zone") || WordAt(i + 2, "area")) cue->end = i + 3;
      return true;
    }
    if (!In(*kNoWhat, next)) return false;
    cue->end = i + 2;
    if (WordAt(i + 2, "with") || WordAt(i + 2, "on") || WordAt(i + 2, "of") ||
        WordAt(i + 2, "at")) {
      cue->end = i + 3;
    }
    return true;
  }
  if (w == "neither" || w == "without") return true;
  if (w == "except" || w == "excepting" || w == "excluding") {
    if (next == "for") cue->end = i + 2;
    return true;
  }
  if ((w == "other" || w == "rather") && next == "than") {
    cue->end = i + 2;
    return true;
  }
  if (w == "instead" && next == "of") {
    cue->end = i + 2;
    return true;
  }
  if (w == "but") {
    static const auto* const kAny =
        new WordSet{"anything", "anywhere", "everything", "everywhere", "any", "all"};
    for (size_t k = 1; k <= 3 && k <= i; ++k) {
      if (IsPunct(tokens_[i - k])) break;
      if (In(*kAny, Lower(i - k))) return true;
    }
    return false;
  }
  if (w == "refrain" || w == "refraining") {
    if (next == "from") cue->end = i + 2;
    return true;
  }
  if (w == "off") {
    if (next == "limits" || next == "limit") {
      cue->post = true;
      cue->end = i + 2;
      return true;
    }
    for (size_t k = 1; k <= 4 && k <= i; ++k) {
      if (IsPunct(tokens_[i - k])) break;
      if (In(*kKeepers, Lower(i - k))) {
        cue->strong = false;
        cue->strip_begin = i - k;
        return true;
      }
    }
    return false;
  }
  if ((w == "away" && next == "from") || (w == "clear" && next == "of")) {
    cue->end = i + 2;
    cue->strong = false;
    for (size_t k = 1; k <= 4 && k <= i; ++k) {
      if (IsPunct(tokens_[i - k])) break;
      if (In(*kKeepers, Lower(i - k))) cue->strip_begin = i - k;
    }
    return true;
  }
  if (w == "leave" || w == "leaving" || w == "leaves") {
    for (size_t j = i + 1; j < tokens_.size() && j <= i + 8; ++j) {
      if (IsPunct(tokens_[j])) break;
      const std::string& x = tokens_[j].lower;
      if (x == "alone" || x == "untouched" || (x == "be" && j > i + 1)) {
        cue->leave = true;
        cue->leave_close = j;
        return true;
      }
    }
    return false;
  }
  if (w == "untouched" || w == "forbidden" || w == "prohibited" || w == "banned" || w == "taboo") {
    cue->post = true;
    return true;
  }
  if (w == "out" && next == "of" && (WordAt(i + 2, "bounds") || WordAt(i + 2, "limits"))) {
    cue->post = true;
    cue->end = i + 3;
    return true;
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
    return after < tokens_.size() && (tokens_[after].kind == Kind::kComma || WordAt(after, "and") ||
                                      WordAt(after, "or") || WordAt(after, "nor"));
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
      if (t.lower != "not" && t.lower != "nor" && CueAt(j, &inner) && inner.strong && !inner.post) {
        break;
      }
    }
    if (In(Pronouns(), t.lower)) has_content = true;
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
    // "it is forbidden to ...", "it's not ...".
    if (b >= 2 && Lower(b - 2) == "it" && (Lower(b - 1) == "is" || Lower(b - 1) == "'s")) {
      b -= 2;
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

bool Analysis::ResolvePronoun(size_t before) {
  // The most recent part named before the cue that is not where to grasp.
  for (auto it = mentions_.rbegin(); it != mentions_.rend(); ++it) {
    if (it->end > before || it->parts.empty()) continue;
    if (IsTargetContext(*it)) continue;
    for (int p : it->parts) Flag(p);
    return true;
  }
  return false;
}

bool Analysis::CaptureNounPhrase(size_t s, size_t e) {
  static const auto* const kSkip = new WordSet{
      "touch", "touching", "contact", "contacting", "grab",     "grabbing", "grasp",   "grasping",
      "hold",  "holding",  "grip",    "gripping",   "the",      "its",      "their",   "any",
      "a",     "an",       "your",    "on",         "with",     "by",       "at",      "of",
      "from",  "to",       "using",   "use",        "put",      "putting",  "fingers", "finger",
      "hand",  "hands",    "near",    "onto",       "place",    "placing",  "press",   "pressing",
      "let",   "lay",      "ever",    "even",       "anywhere", "all",      "at"};
  size_t j = s;
  while (j < e && IsWord(tokens_[j]) && In(*kSkip, tokens_[j].lower)) ++j;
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
  if (words.empty()) return false;
  for (const auto& o : object_phrases_) {
    if (words == o) return false;
  }
  // Singular key: "zippers" → "zipper".
  std::string key = ontology::NormalizeName(absl::StrJoin(words, " "));
  if (key.size() > 3 && key.back() == 's' && key[key.size() - 2] != 's') key.pop_back();
  Flag(DynamicIndex(key));
  return true;
}

void Analysis::Strip(size_t b, size_t e) {
  b = ExtendBack(b);
  for (size_t k = b; k < e && k < tokens_.size(); ++k) removed_[k] = true;
  spans_.push_back({b, e});
  consumed_until_ = std::max(consumed_until_, e);
}

void Analysis::ProcessCue(const Cue& cue) {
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
    if (!found && lex_.spec == nullptr) CaptureNounPhrase(cue.end, cue.leave_close);
    Strip(cue.strip_begin, ExtendReason(close));
    return;
  }

  const size_t s = cue.end;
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
    if (!inside && In(OutcomeWords(), tokens_[k].lower)) {
      outcome = k;
      break;
    }
  }
  bool found = false;
  size_t strip_begin = cue.strip_begin;
  if (outcome < first_mention) {
    // An outcome negation ("avoid dropping it"): nothing is forbidden.
  } else if (first_mention < e) {
    found = FlagMentionsIn(s, e);
  } else {
    for (size_t k = s; k < e; ++k) {
      if (In(Pronouns(), tokens_[k].lower)) {
        found = ResolvePronoun(cue.begin);
        break;
      }
    }
    if (!found && (cue.post || cue.post_ok)) {
      // "the spout is off-limits", "the lid must not be touched": back to the clause start.
      size_t b = cue.begin;
      const auto ends_mention = [&](size_t k) {
        for (const Mention& m : mentions_) {
          if (m.end == k && (!m.parts.empty() || !m.alt.empty())) return true;
        }
        return false;
      };
      while (b > 0 && IsWord(tokens_[b - 1])) {
        const std::string& w = tokens_[b - 1].lower;
        // "the spout and the lid are off-limits": a list of parts goes on past "and".
        if ((w == "and" || w == "or") && b >= 2 && ends_mention(b - 1)) {
          --b;
          continue;
        }
        if (w == "and" || w == "but" || w == "while" || w == "so" || w == "or" || w == "yet" ||
            w == "whereas" || w == "because" || w == "since") {
          break;
        }
        --b;
      }
      found = FlagMentionsIn(b, cue.begin);
      if (found) strip_begin = b;
    }
    if (!found && cue.strong && lex_.spec == nullptr && outcome == e) {
      found = CaptureNounPhrase(s, e);
    }
  }
  // A spatial phrase that forbids nothing ("hold it away from your face") is not a negation.
  if (!cue.strong && !found) {
    // ... unless it names a thing ("stay off the trigger" on a drill without one): strip it.
    const bool names_thing =
        s < e && (WordAt(s, "the") || WordAt(s, "its") || WordAt(s, "any") || WordAt(s, "that"));
    if (!names_thing) return;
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

std::string Analysis::Rewrite(const std::string& display) const {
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
    if (next < n && IsInnerPunct(tokens_[next]) && more_after && !sentence_start &&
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
  if (clean.empty()) return "Grasp the " + display + ".";

  std::string out;
  bool has_verb = false;
  for (const auto& s : clean) {
    for (const Token* t : s) {
      if (In(GraspVerbs(), t->lower) || t->lower == "up") has_verb = true;
    }
  }
  for (size_t si = 0; si < clean.size(); ++si) {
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
    r.positive_instruction = analysis.Rewrite(spec->display);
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
    r.positive_instruction = analysis.Rewrite(display);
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
