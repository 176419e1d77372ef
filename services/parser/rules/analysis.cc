#include "services/parser/rules/analysis.h"

#include <algorithm>
#include <set>

#include "absl/strings/match.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "services/parser/rules/word_classes.h"

namespace negrasp::parser::rules {

Analysis::Analysis(const CategoryLexicon& lex, std::string_view category, std::string_view text)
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

void Analysis::Run() {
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
    const auto [b, e] = spans_.size() > spans ? spans_.back() : std::make_pair(cue.begin, cue.end);
    negations.push_back({b, e, cue_parts_});
  }
  ComputeTargets();
  // A negation all of whose parts are also where to grasp forbids nothing: said, not dropped.
  for (const Negation& n : negations) {
    bool all_targets = true;
    for (int p : n.parts) {
      all_targets = all_targets && std::find(targets_.begin(), targets_.end(), p) != targets_.end();
    }
    if (all_targets) Unresolved(n.begin, n.end, "ambiguous_scope", "");
  }
}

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

bool Analysis::SideMentionAt(size_t i, Mention* m) const {
  // "not the right one": the side of the category's only left/right pair.
  if (lex_.spec == nullptr || !(tokens_[i].lower == "left" || tokens_[i].lower == "right") ||
      !(WordAt(i + 1, "one") || WordAt(i + 1, "side"))) {
    return false;
  }
  m->begin = i;
  m->end = i + 2;
  for (size_t k = 0; k < lex_.spec->parts.size(); ++k) {
    if (lex_.spec->parts[k].side == tokens_[i].lower) m->parts.push_back(static_cast<int>(k));
  }
  return m->parts.size() == 1;
}

void Analysis::FillPartMention(size_t i, const Phrase& phrase, Mention* m) {
  if (lex_.spec == nullptr) {
    std::string key = lex_.keys[phrase.part];
    if (i > 0 && (Lower(i - 1) == "left" || Lower(i - 1) == "right")) {
      key = Lower(i - 1) + "_" + key;
      m->begin = i - 1;
    }
    m->parts.push_back(DynamicIndex(key));
  } else if (phrase.group >= 0) {
    ResolveSides(m, phrase.group);
  } else {
    m->parts.push_back(phrase.part);
    const int g = lex_.part_group[phrase.part];
    // "left and right ear cups": the full right-side phrase plus "left and" before it.
    if (g >= 0 && i >= 2 && (Lower(i - 1) == "and" || Lower(i - 1) == "or")) {
      const std::string& other = Lower(i - 2);
      for (int k : lex_.groups[g]) {
        if (lex_.spec->parts[k].side == other && k != phrase.part) {
          m->parts.insert(m->parts.begin(), k);  // in the order written.
          m->begin = i - 2;
        }
      }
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
    // The longest part phrase (not used as a verb) and the longest object phrase here.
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
    Mention m;
    if (best_object == 0 && best_part == 0) {
      if (SideMentionAt(i, &m)) {
        i = m.end;
        mentions_.push_back(std::move(m));
      } else {
        ++i;
      }
      continue;
    }
    m.begin = i;
    if (best_object >= best_part) {
      m.object = true;
      m.end = i + best_object;
      if (best_part == best_object && part_phrase->part >= 0 && lex_.spec != nullptr) {
        m.alt.push_back(part_phrase->part);
      }
    } else {
      m.end = i + best_part;
      FillPartMention(i, *part_phrase, &m);
    }
    i = m.end;
    mentions_.push_back(std::move(m));
  }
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
    if (!out.empty() && (IsWord(tokens_[k]) || tokens_[k].kind == TokenKind::kOpen)) out += " ";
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
                                  tokens_[k].kind == TokenKind::kComma);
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

}  // namespace negrasp::parser::rules
