#include "common/instructions/internal/writing.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "common/ontology/ontology.h"
#include "common/text/text.h"

namespace negrasp::instructions::internal {

std::string Replace(std::string text, const std::string& key, const std::string& value) {
  for (size_t pos = text.find(key); pos != std::string::npos;
       pos = text.find(key, pos + value.size())) {
    text.replace(pos, key.size(), value);
  }
  return text;
}

std::string Capitalize(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

std::string JoinAnd(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += (i + 1 == items.size()) ? " and " : ", ";
    out += items[i];
  }
  return out;
}

// Lower-cased words: letters, digits and inner apostrophes.
std::vector<std::string> Words(std::string_view text) {
  return text::LowerWords(text, {text::Apostrophes::kInner});
}

bool ContainsSequence(const std::vector<std::string>& words, const std::vector<std::string>& seq) {
  if (seq.empty() || seq.size() > words.size()) return false;
  for (size_t i = 0; i + seq.size() <= words.size(); ++i) {
    if (std::equal(seq.begin(), seq.end(), words.begin() + i)) return true;
  }
  return false;
}

// Splits at , ; : . ! ? and dashes (ASCII " - " and the UTF-8 em/en dash).
std::vector<std::string> Clauses(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    bool split = c == ',' || c == ';' || c == ':' || c == '.' || c == '!' || c == '?';
    if (c == '-' && i > 0 && i + 1 < text.size() && text[i - 1] == ' ' && text[i + 1] == ' ') {
      split = true;
    }
    if (static_cast<unsigned char>(c) == 0xE2 && i + 2 < text.size() &&
        static_cast<unsigned char>(text[i + 1]) == 0x80 &&
        (static_cast<unsigned char>(text[i + 2]) == 0x94 ||
         static_cast<unsigned char>(text[i + 2]) == 0x93)) {
      split = true;
      i += 2;
    }
    if (split) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// ---- Reasons, keyed by the part's display word (and category where it matters) ----
std::vector<std::string> ReasonsFor(const std::string& category, const std::string& part_name) {
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  std::string display = part_name;
  if (spec != nullptr) {
    const int idx = ontology::PartIndex(*spec, part_name);
    if (idx >= 0) display = spec->parts[idx].display;
  }
  const bool hot_vessel = category == "teapot" || category == "kettle" || category == "frying_pan";
  if (display == "blade") return {"it is sharp", "it could cut the fingers", "the edge is sharp"};
  if (display == "blades") {
    return {"they are sharp", "they could cut the fingers", "the edges are sharp"};
  }
  if (category == "screwdriver" && display == "shaft") {
    return {"the tip is sharp", "it is greasy"};
  }
  if (category == "power_drill" && display == "chuck") return {"it can spin", "the bit is sharp"};
  if (category == "hammer" && display == "head") return {"it is heavy", "it is greasy"};
  if (display == "handle" || display == "grip" || display == "handles") {
    return {"it is greasy", "it is sticky", "it is wet", "it is loose"};
  }
  if (hot_vessel) {
    return {"it is hot", "it may still be hot", "it could burn the hand"};
  }
  if (category == "mug" || category == "cup" || category == "bowl") {
    return {"it could spill", "the coffee inside is hot", "the drink could spill"};
  }
  if (category == "wine_glass" || category == "eyeglasses") {
    return {"it is fragile", "it smudges easily", "it could break"};
  }
  if (category == "toothbrush" && display == "head") {
    return {"the bristles are wet", "it is not clean"};
  }
  if (category == "spray_bottle") return {"it might spray", "it could go off"};
  if (category == "lotion_pump" && display == "pump") {
    return {"it might squirt lotion", "it is sticky"};
  }
  if (category == "hair_dryer" && display == "nozzle") return {"it gets hot", "it may be hot"};
  if (category == "flashlight" && display == "head") {
    return {"the lens smudges easily", "it gets hot"};
  }
  if (category == "headphones") return {"the cushions are delicate", "it bends easily"};
  if (category == "pen" && display == "cap") return {"it comes off easily", "it is loose"};
  return {"it is fragile", "it is dirty", "it is delicate", "it was just cleaned"};
}

// ---- Grasp clause (the positive part of a sentence) ----
// Scissors, eyeglasses and headphones are plural nouns: "hold them", "their handles".
bool PluralCategory(const std::string& category) {
  return category == "scissors" || category == "eyeglasses" || category == "headphones";
}

std::string FixPronouns(const std::string& category, const std::string& text) {
  if (!PluralCategory(category)) return text;
  std::string out;
  std::string word;
  auto flush = [&]() {
    if (word == "it") {
      out += "them";
    } else if (word == "its") {
      out += "their";
    } else {
      out += word;
    }
    word.clear();
  };
  for (char c : text) {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      word.push_back(c);
    } else {
      flush();
      out.push_back(c);
    }
  }
  flush();
  return out;
}

std::string ObjectPhrase(const std::string& category, Rng* rng) {
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr) return Replace(category, "_", " ");
  if (!spec->aliases.empty() && rng->Chance(0.2)) {
    const std::string& alias = rng->Pick(spec->aliases);
    // Aliases that read as descriptions ("cup with a handle") would name a part; skip them.
    if (alias.find(' ') == std::string::npos) return alias;
  }
  return spec->display;
}

std::string IntentTail(const std::string& intent, Rng* rng) {
  static const std::map<std::string, std::vector<std::string>>* const kTails =
      new std::map<std::string, std::vector<std::string>>{
          {"use", {" to use it", " so that you can use it", " ready to use it"}},
          {"hold", {" and hold it", " to hold it steady", " and keep holding it"}},
          {"lift", {" and lift it", " to lift it up", " and raise it"}},
          {"hand over", {" to hand it over", " and pass it to someone", " to give it to me"}},
      };
  auto it = kTails->find(intent);
  return it == kTails->end() ? "" : rng->Pick(it->second);
}

// Target parts of a grasp: touched parts other than `exclude`, most-touched (by links) first,
// at most two.
std::vector<int> TargetParts(const GraspFacts& facts, int exclude) {
  std::vector<std::pair<int, int>> scored;  // (-link count, part)
  for (int p : facts.touched_parts) {
    if (p == exclude || p < 0 || p >= static_cast<int>(facts.part_names.size())) continue;
    int links = 0;
    for (int lp : facts.link_contact_part) links += lp == p;
    scored.push_back({-links, p});
  }
  std::sort(scored.begin(), scored.end());
  std::vector<int> out;
  for (size_t i = 0; i < scored.size() && i < 2; ++i) out.push_back(scored[i].second);
  return out;
}

std::string ChooseMention(const std::string& category, const std::string& part_name, Rng* rng) {
  const std::vector<std::string> m = PartMentions(category, part_name);
  if (m.empty()) return part_name;
  if (m.size() == 1 || rng->Chance(0.7)) return m[0];
  return m[1 + rng->Uniform(m.size() - 1)];
}

}  // namespace negrasp::instructions::internal
