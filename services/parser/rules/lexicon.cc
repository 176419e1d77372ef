#include "services/parser/rules/lexicon.h"

#include <algorithm>
#include <set>

#include "absl/strings/str_join.h"
#include "services/parser/rules/word_classes.h"
#include "services/parser/stemmer.h"

namespace negrasp::parser::rules {

namespace {

void SortPhrases(std::vector<Phrase>* phrases) {
  std::stable_sort(phrases->begin(), phrases->end(), [](const Phrase& a, const Phrase& b) {
    return a.words.size() > b.words.size();
  });
}

// Common part nouns of objects outside the ontology ("the trigger", "the zipper").
std::vector<std::string> GenericPartNouns() {
  return {"handle",     "lid",        "cap",        "body",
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
}

}  // namespace

CategoryLexicon BuildKnownLexicon(const ontology::CategorySpec& spec) {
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

CategoryLexicon BuildGenericLexicon() {
  CategoryLexicon lex;
  std::vector<std::string> phrases = GenericPartNouns();
  for (const ontology::CategorySpec& c : ontology::Categories()) {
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

}  // namespace negrasp::parser::rules
