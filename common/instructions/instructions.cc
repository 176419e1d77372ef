#include "common/instructions/instructions.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <random>
#include <set>
#include <unordered_set>

#include "common/instructions/negation_vocabulary.h"
#include "common/ontology/ontology.h"
#include "common/text/text.h"

namespace negrasp::instructions {
namespace {

// ---- Deterministic randomness (raw mt19937_64 draws: identical on every standard library) ----
uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class Rng {
 public:
  explicit Rng(uint64_t seed) : gen_(SplitMix64(seed)) {}
  int Uniform(size_t n) { return n <= 1 ? 0 : static_cast<int>(gen_() % n); }
  double Real() { return static_cast<double>(gen_() >> 11) * (1.0 / 9007199254740992.0); }
  bool Chance(double p) { return Real() < p; }
  template <typename T>
  const T& Pick(const std::vector<T>& v) {
    return v[Uniform(v.size())];
  }
  uint64_t Next() { return gen_(); }

 private:
  std::mt19937_64 gen_;
};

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

// ---- Tone styles ----
struct Wrap {
  std::string pattern;  // "{S}" capitalised body, "{s}" lower-case body.
  // What the body must start with: 0 anything, 1 an imperative ("Please ..."), 2 the grasp verb
  // ("Could you ...?").
  int needs;
};
struct ToneStyle {
  std::vector<std::string> verbs;
  std::vector<Wrap> wraps;
  bool technical = false;
};

const ToneStyle& Style(const std::string& tone) {
  static const std::map<std::string, ToneStyle>* const kStyles = new std::map<std::string,
                                                                             ToneStyle>{
      {"plain",
       {{"grasp", "pick up", "hold", "lift", "take", "grip"},
        {{"{S}.", 0}, {"{S}.", 0}, {"Now {s}.", 1}}}},
      {"polite",
       {{"grasp", "pick up", "hold", "lift", "take"},
        {{"Please {s}.", 1},
         {"Could you {s}?", 2},
         {"{S}, please.", 0},
         {"Would you kindly {s}?", 2},
         {"I'd like you to {s}.", 2}}}},
      {"casual",
       {{"grab", "pick up", "snag", "take hold of", "hang on to"},
        {{"{S}.", 0}, {"Just {s}.", 2}, {"Go ahead and {s}.", 2}, {"Okay, {s}.", 0}}}},
      {"firm",
       {{"grasp", "hold", "seize", "grip", "secure"},
        {{"{S}!", 0}, {"Carefully {s}.", 2}, {"Listen: {s}.", 0},
         {"Important: {s}.", 0}}}},
      {"technical",
       {{"execute a grasp on", "perform a grasp of", "establish a grasp on", "acquire"},
        {{"{S}.", 0}, {"Task: {s}.", 0}, {"Instruction: {s}.", 0}},
        true}},
  };
  auto it = kStyles->find(tone);
  return it != kStyles->end() ? it->second : kStyles->at("plain");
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

// "hold the mug by its body with the thumb and index finger" (no final punctuation).
std::string GraspClause(const ToneStyle& style, const std::string& verb, const std::string& obj,
                        const std::vector<std::string>& target_mentions,
                        const std::string& fingers, Rng* rng) {
  std::string clause;
  if (target_mentions.empty()) {
    clause = verb + " the " + obj;
  } else {
    const std::string parts = JoinAnd(target_mentions);
    const int form = style.technical ? 1 + rng->Uniform(3) : rng->Uniform(5);
    switch (form) {
      case 0:
        clause = verb + " the " + obj + " by the " + parts;
        break;
      case 1:
        clause = verb + " the " + parts + " of the " + obj;
        break;
      case 2:
        clause = verb + " the " + obj + "'s " + parts;
        break;
      case 3:
        clause = style.technical ? verb + " the " + obj + " at the " + parts
                                 : verb + " the " + obj + " around the " + parts;
        break;
      default:
        clause = verb + " the " + obj + " by its " + parts;
        break;
    }
  }
  if (!fingers.empty()) clause += (rng->Chance(0.5) ? " with " : " using ") + fingers;
  return clause;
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

}  // namespace

// ---- Tables ----
const std::vector<std::string>& Tones() {
  static const std::vector<std::string>* const kTones =
      new std::vector<std::string>{"plain", "polite", "casual", "firm", "technical"};
  return *kTones;
}

const std::vector<std::string>& ClauseOrders() {
  static const std::vector<std::string>* const kOrders =
      new std::vector<std::string>{"negation_first", "negation_last", "negation_only"};
  return *kOrders;
}

const std::vector<AvoidanceExpression>& AvoidanceExpressions() {
  // The twelve expressions of the NegGrasp directives (Appendix "Datasets"); the wordings are
  // ours. Every clause carries an explicit negative cue next to the part mention.
  static const std::vector<AvoidanceExpression>* const kExpr = new std::vector<
      AvoidanceExpression>{
      {"do_not_touch",
       "do not touch",
       {"do not touch the {part}", "do not touch the {part} at all",
        "do not put your fingers on the {part}"},
       {"but do not touch the {part}", "and do not touch the {part}"}},
      {"avoid",
       "avoid",
       {"avoid the {part}", "avoid touching the {part}", "avoid any contact with the {part}"},
       {"while avoiding the {part}", "avoiding the {part}"}},
      {"never_touch",
       "never touch",
       {"never touch the {part}", "never let the hand touch the {part}",
        "never lay a finger on the {part}"},
       {"but never the {part}", "and never touch the {part}"}},
      {"keep_fingers_off",
       "keep your fingers off",
       {"keep your fingers off the {part}", "keep every finger off the {part}",
        "keep the fingers off the {part}"},
       {"while keeping your fingers off the {part}", "keeping every finger off the {part}"}},
      {"without_touching",
       "without touching",
       {"do it without touching the {part}", "work without touching the {part}"},
       {"without touching the {part}", "without making contact with the {part}",
        "without a single finger on the {part}"}},
      {"stay_away_from",
       "stay away from",
       {"stay away from the {part}", "keep the hand away from the {part}",
        "stay well away from the {part}"},
       {"while staying away from the {part}", "staying well away from the {part}"}},
      {"steer_clear_of",
       "steer clear of",
       {"steer clear of the {part}", "steer your fingers clear of the {part}"},
       {"while steering clear of the {part}", "steering clear of the {part}"}},
      {"must_not_contact",
       "must not contact",
       {"the hand must not contact the {part}", "your fingers must not contact the {part}",
        "the {part} must not be contacted"},
       {"and the hand must not contact the {part}", "but the fingers must not contact the {part}"}},
      {"leave_alone",
       "leave ... alone",
       {"leave the {part} alone", "leave the {part} alone entirely"},
       {"but leave the {part} alone", "and leave the {part} alone"}},
      {"refrain_from_touching",
       "refrain from touching",
       {"refrain from touching the {part}", "refrain from contacting the {part}"},
       {"and refrain from touching the {part}", "but refrain from touching the {part}"}},
      {"except",
       "except",
       {"touch any part except the {part}", "anything is fine except the {part}"},
       {"at any part except the {part}", "anywhere except the {part}"}},
      {"dont_grab",
       "don't grab",
       {"don't grab the {part}", "don't grab it by the {part}"},
       {"but don't grab the {part}", "and don't grab it by the {part}"}},
  };
  return *kExpr;
}

int ExpressionIndex(std::string_view id) {
  const auto& all = AvoidanceExpressions();
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

const std::vector<std::string>& NegationCues() {
  // The shared table's negative phrases (common/instructions/negation_vocabulary.h).
  static const std::vector<std::string>* const kCues = [] {
    auto* out = new std::vector<std::string>;
    for (const NegationCue& c : NegationCueTable()) {
      if (IsNegative(c.role) && c.role != CueRole::kLabelValue) out->push_back(c.phrase);
    }
    return out;
  }();
  return *kCues;
}

const std::vector<std::string>& Intents() {
  static const std::vector<std::string>* const kIntents =
      new std::vector<std::string>{"use", "hold", "lift", "hand over"};
  return *kIntents;
}

std::vector<std::string> PartMentions(std::string_view category, std::string_view part_name) {
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  std::vector<std::string> out;
  if (spec == nullptr || ontology::PartIndex(*spec, part_name) < 0) {
    std::string name(part_name);
    const std::string prefix = ontology::NormalizeName(category) + "_";
    if (name.rfind(prefix, 0) == 0) name = name.substr(prefix.size());
    out.push_back(Replace(name, "_", " "));
    return out;
  }
  const int idx = ontology::PartIndex(*spec, part_name);
  const ontology::PartSpec& part = spec->parts[idx];
  // Words that name the object itself or another part are ambiguous mentions.
  std::set<std::string> taken = {spec->display, spec->noun, spec->name};
  for (const auto& a : spec->aliases) taken.insert(a);
  for (size_t k = 0; k < spec->parts.size(); ++k) {
    if (static_cast<int>(k) == idx) continue;
    for (const auto& s : spec->parts[k].synonyms) taken.insert(s);
  }
  out.push_back(part.display);
  auto names_object = [&](const std::string& s) {
    if (spec->display.find(s) != std::string::npos) return true;  // "bottle" in "spray bottle"
    for (const auto& a : spec->aliases) {
      if (a.find(s) != std::string::npos) return true;
    }
    return false;
  };
  for (const auto& s : part.synonyms) {
    if (s == part.display || taken.count(s) || names_object(s)) continue;
    out.push_back(s);
  }
  return out;
}

std::string FingerPhrase(const GraspFacts& facts, const std::vector<int>& parts) {
  auto counts = [&](int link) {
    const int p = facts.link_contact_part[link];
    if (p < 0) return false;
    return parts.empty() || std::find(parts.begin(), parts.end(), p) != parts.end();
  };
  auto any = [&](int lo, int hi) {
    for (int l = lo; l <= hi; ++l) {
      if (counts(l)) return true;
    }
    return false;
  };
  const bool palm = counts(0);
  const bool thumb = any(14, 16);
  std::vector<std::string> fingers;  // non-thumb fingers touching
  if (any(1, 3)) fingers.push_back("index");
  if (any(4, 6)) fingers.push_back("middle");
  if (any(7, 9)) fingers.push_back("ring");
  if (any(10, 13)) fingers.push_back("little");
  std::string digits;
  if (thumb && fingers.size() == 4) {
    digits = "all five fingers";
  } else if (!thumb && fingers.size() == 4) {
    digits = "four fingers";
  } else if (!fingers.empty()) {
    const std::string noun = fingers.size() == 1 ? " finger" : " fingers";
    if (thumb) {
      std::vector<std::string> all = {"thumb"};
      all.insert(all.end(), fingers.begin(), fingers.end());
      digits = "the " + JoinAnd(all) + noun;
    } else {
      digits = "the " + JoinAnd(fingers) + noun;
    }
  } else if (thumb) {
    digits = "the thumb";
  }
  if (palm) return digits.empty() ? "the palm" : "the palm and " + digits;
  return digits;
}

PositiveInstruction WritePositive(const GraspFacts& facts, uint64_t seed) {
  Rng rng(seed ^ 0x5057u);
  PositiveInstruction out;
  out.intent = rng.Pick(Intents());
  const std::vector<int> targets = TargetParts(facts, -1);
  std::vector<std::string> mentions;
  for (int p : targets) {
    out.target_parts.push_back(facts.part_names[p]);
    mentions.push_back(ChooseMention(facts.category, facts.part_names[p], &rng));
  }
  const std::string obj = ObjectPhrase(facts.category, &rng);
  const std::string fingers = rng.Chance(0.6) ? FingerPhrase(facts, targets) : "";
  static const std::vector<std::string> kVerbs = {"grasp", "pick up", "hold", "grip", "take",
                                                  "grab"};
  const std::string verb = rng.Pick(kVerbs);
  const std::string tail = IntentTail(out.intent, &rng);
  const std::string parts = JoinAnd(mentions);
  std::string text;
  const int form = mentions.empty() ? 0 : rng.Uniform(5);
  static const ToneStyle plain{{}, {}, false};
  switch (form) {
    case 3:
      if (!fingers.empty()) {
        text = "Use " + fingers + " to " + verb + " the " + obj + "'s " + parts + tail + ".";
        break;
      }
      [[fallthrough]];
    case 4: {
      const std::string intent_verb = out.intent;
      text = "To " + intent_verb + " the " + obj + ", " + verb + " it by the " + parts +
             (fingers.empty() ? "" : " with " + fingers) + ".";
      break;
    }
    default:
      text = Capitalize(GraspClause(plain, verb, obj, mentions, fingers, &rng)) + tail + ".";
      break;
  }
  out.text = FixPronouns(facts.category, text);
  return out;
}

std::optional<std::string> TemplateWriter(const Directive& d) {
  if (d.request == nullptr) return std::nullopt;
  Rng rng(d.seed);
  const auto& expressions = AvoidanceExpressions();
  if (d.expression < 0 || d.expression >= static_cast<int>(expressions.size())) {
    return std::nullopt;
  }
  const AvoidanceExpression& expr = expressions[d.expression];
  const GraspFacts& facts = d.request->facts;
  const ToneStyle& style = Style(d.tone);
  const std::string obj = ObjectPhrase(facts.category, &rng);
  const std::string verb = rng.Pick(style.verbs);

  std::vector<std::string> target_mentions;
  std::vector<int> target_idx;
  for (const auto& t : d.target_parts) {
    target_mentions.push_back(ChooseMention(facts.category, t, &rng));
    for (size_t k = 0; k < facts.part_names.size(); ++k) {
      if (facts.part_names[k] == t) target_idx.push_back(static_cast<int>(k));
    }
  }
  std::string fingers;
  if (!target_idx.empty() && rng.Chance(0.5)) fingers = FingerPhrase(facts, target_idx);
  std::string grasp = GraspClause(style, verb, obj, target_mentions, fingers, &rng);
  // Intent tails read badly before an embedded prohibition, so only the two-clause orders get one.
  if (d.clause_order != "negation_only" && rng.Chance(0.3)) {
    const std::string tail = IntentTail(rng.Pick(Intents()), &rng);
    if (tail.find(verb) == std::string::npos) grasp += tail;  // no "lift it to lift it up"
  }
  grasp = FixPronouns(facts.category, grasp);

  const std::string part_np = (rng.Chance(0.2) ? "its " : "the ") + std::string("{part}");
  auto fill = [&](const std::string& tmpl) {
    std::string s = FixPronouns(facts.category, Replace(tmpl, "the {part}", part_np));
    return Replace(s, "{part}", d.forbidden_mention);
  };
  const std::string reason_tail = [&]() -> std::string {
    if (!d.want_reason || d.reason.empty()) return "";
    static const std::vector<std::string> kJoin = {" because ", " since ", " as ", "; "};
    return rng.Pick(kJoin) + d.reason;
  }();

  std::string body;
  int body_kind = 0;  // 0 other, 1 imperative, 2 grasp verb first (see Wrap::needs).
  if (d.clause_order == "negation_first") {
    std::string neg;
    std::string join;
    if (expr.id == "without_touching") {
      neg = fill(rng.Pick(expr.embedded));
      join = ", ";
    } else if (expr.id == "except") {
      neg = fill("except for the {part}");
      join = rng.Chance(0.5) ? ", " : ", feel free to ";
    } else {
      neg = fill(rng.Pick(expr.clauses));
      static const std::vector<std::string> kJoin = {"; ", ", and ", ": ", " - "};
      join = rng.Pick(kJoin);
      if (!target_mentions.empty() && rng.Chance(0.3)) join = ". Instead, ";
    }
    static const std::set<std::string> kNotImperative = {"the", "your", "its", "without",
                                                          "except"};
    body_kind = kNotImperative.count(neg.substr(0, neg.find(' '))) ? 0 : 1;
    if (!reason_tail.empty() && reason_tail[0] == ';') {
      body = neg + " (" + reason_tail.substr(2) + ")" + join + grasp;
    } else {
      body = neg + reason_tail + join + grasp;
    }
  } else if (d.clause_order == "negation_only") {
    const std::string embedded = fill(rng.Pick(expr.embedded));
    const std::string first_word = embedded.substr(0, embedded.find(' '));
    const bool gerund = first_word.size() > 3 && first_word.compare(first_word.size() - 3, 3,
                                                                   "ing") == 0;
    body = grasp + (gerund ? ", " : " ") + embedded + reason_tail;
    body_kind = 2;
  } else {  // negation_last
    static const std::vector<std::string> kJoin = {", but ", "; ", ", and ", " but ",
                                                   ". Also, "};
    std::string join = rng.Pick(kJoin);
    body = grasp + join + fill(rng.Pick(expr.clauses)) + reason_tail;
    body_kind = 2;
  }

  std::vector<const Wrap*> wraps;
  for (const Wrap& w : style.wraps) {
    if (w.needs == 0 || (w.needs == 1 && body_kind >= 1) || (w.needs == 2 && body_kind == 2)) {
      wraps.push_back(&w);
    }
  }
  const Wrap* wrap = wraps[rng.Uniform(wraps.size())];
  // A question wrap around two sentences ("... Also, ...?") reads wrongly: fall back to a plain one.
  if (wrap->pattern.back() == '?' && body.find(". ") != std::string::npos) wrap = wraps[0];
  std::string text = Replace(wrap->pattern, "{S}", Capitalize(body));
  text = Replace(text, "{s}", body);
  return Capitalize(text);
}

// ---- The held-out family writer ----
namespace {

// Past participles of the family writer's verbs (the passive family).
const std::map<std::string, std::string>& Participles() {
  static const std::map<std::string, std::string>* const k = new std::map<std::string, std::string>{
      {"grasp", "grasped"}, {"hold", "held"},  {"pick up", "picked up"},
      {"grip", "gripped"},  {"take", "taken"}, {"lift", "lifted"}};
  return *k;
}

// "the a, the b or the c".
std::string JoinOr(const std::vector<std::string>& mentions) {
  std::string out;
  for (size_t i = 0; i < mentions.size(); ++i) {
    if (i > 0) out += (i + 1 == mentions.size()) ? " or " : ", ";
    out += "the " + mentions[i];
  }
  return out;
}

// True when `part_name` is the part "the {object} itself" means (the parser's convention too:
// the object's body).
bool IsBodyPart(const std::string& category, const std::string& part_name) {
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr) return false;
  const int idx = ontology::PartIndex(*spec, part_name);
  return idx >= 0 && spec->parts[idx].display == "body";
}

struct FamilyText {
  std::string obj, verb, forbidden, grasp;  // grasp: "hold the mug by the body" (no period)
  std::vector<std::string> targets;         // target mentions
};

std::string NegationBeforePart(const FamilyText& t, Rng* rng) {
  switch (rng->Uniform(4)) {
    case 3:
      return "Under no circumstances should the " + t.forbidden + " be touched; " + t.grasp + ".";
    case 0:
      return "Not the " + t.forbidden + ": " + t.grasp + ".";
    case 1:
      return "Never the " + t.forbidden + " - " + t.grasp + (t.targets.empty() ? "" : " instead") +
             ".";
    default:
      return "No fingers on the " + t.forbidden + ", " + t.grasp + ".";
  }
}

std::string Passive(const FamilyText& t, Rng* rng) {
  const std::string done = Participles().at(t.verb);
  const std::string by = t.targets.empty() ? "" : " by the " + JoinAnd(t.targets);
  switch (rng->Uniform(4)) {
    case 3:
      return "Contact with the " + t.forbidden + " is to be avoided: the " + t.obj + " is " + done +
             by + ".";
    case 0:
      return "The " + t.forbidden + " must not be touched; the " + t.obj + " is to be " + done +
             by + ".";
    case 1:
      return "The " + t.obj + " should be " + done + by + ", and the " + t.forbidden +
             " is not to be touched.";
    default:
      return "The " + t.forbidden + " is never to be touched while the " + t.obj + " is " + done +
             by + ".";
  }
}

std::string List(const FamilyText& t, const std::vector<std::string>& allowed, Rng* rng) {
  if (allowed.size() < 2) {
    return "Palm, thumb and fingers: " + t.grasp + ", and not one of them on the " + t.forbidden +
           ".";
  }
  if (rng->Chance(0.5)) {
    return Capitalize(t.verb) + " the " + t.obj + " by " + JoinOr(allowed) + ", but not the " +
           t.forbidden + ".";
  }
  return "Allowed: " + JoinOr(allowed) + "; not the " + t.forbidden + ". " + Capitalize(t.grasp) +
         ".";
}

// `{reason}` stays a placeholder (its pronouns are the part's, not the object's).
// `pronoun_reason`: the reason starts with "it" or "they" (the part), so it can open the
// sentence with the part named and the prohibition refer back to it.
std::string ReasonFirst(const FamilyText& t, bool pronoun_reason, Rng* rng) {
  static const std::vector<std::string> kLead = {"Since ", "Because ", "As "};
  const std::string lead = rng->Pick(kLead) + "{reason}";
  switch (rng->Uniform(pronoun_reason ? 4 : 3)) {
    case 3:
      return "{reason_of_part} so do not touch {pronoun} and " + t.grasp + ".";
    case 0:
      return lead + ", do not touch the " + t.forbidden + "; " + t.grasp + ".";
    case 1:
      return lead + ", the " + t.forbidden + " must not be touched - " + t.grasp + ".";
    default:
      return lead + ", keep your fingers off the " + t.forbidden + " and " + t.grasp + ".";
  }
}

std::string Coreference(const FamilyText& t, bool itself, bool plural, Rng* rng) {
  if (itself) {
    const std::string self = plural ? " themselves" : " itself";
    return rng->Chance(0.5)
               ? Capitalize(t.verb) + " the " + t.obj + self + ", not its " + t.forbidden + "."
               : Capitalize(t.verb) + " the " + t.obj + self + " and never its " + t.forbidden +
                     ".";
  }
  return rng->Chance(0.5) ? Capitalize(t.grasp) + "; its " + t.forbidden + " must not be touched."
                          : Capitalize(t.grasp) + ", but never touch its " + t.forbidden + ".";
}

std::string Exclusive(const FamilyText& t, Rng* rng) {
  if (t.targets.empty()) {
    return Capitalize(t.verb) + " the " + t.obj + " anywhere but the " + t.forbidden + ".";
  }
  const std::string target = JoinAnd(t.targets);
  return rng->Chance(0.5)
             ? Capitalize(t.verb) + " the " + t.obj + " only by the " + target + ", never by the " +
                   t.forbidden + "."
             : "Touch only the " + target + " of the " + t.obj + ", not the " + t.forbidden + ".";
}

}  // namespace

const std::vector<std::string>& HeldOutFamilies() {
  static const std::vector<std::string>* const k = new std::vector<std::string>{
      "negation_before_part", "passive", "list", "reason_first", "coreference", "exclusive"};
  return *k;
}

const std::string& FamilyOf(const Directive& d) {
  return HeldOutFamilies()[SplitMix64(d.seed ^ 0xFA11u) % HeldOutFamilies().size()];
}

std::optional<std::string> FamilyWriter(const Directive& d) {
  if (d.request == nullptr || d.forbidden_mention.empty()) return std::nullopt;
  Rng rng(d.seed);
  const GraspFacts& facts = d.request->facts;
  const std::string& category = facts.category;
  static const std::vector<std::string> kVerbs = {"grasp", "hold", "pick up",
                                                  "grip",  "take", "lift"};
  FamilyText t;
  t.obj = ObjectPhrase(category, &rng);
  t.verb = rng.Pick(kVerbs);
  t.forbidden = d.forbidden_mention;
  for (const std::string& p : d.target_parts) t.targets.push_back(ChooseMention(category, p, &rng));
  t.grasp = t.verb + " the " + t.obj + (t.targets.empty() ? "" : " by the " + JoinAnd(t.targets));
  const std::string& family = FamilyOf(d);
  const bool has_reason = d.want_reason && !d.reason.empty();
  const std::string reason =
      has_reason ? d.reason : rng.Pick(ReasonsFor(category, d.request->forbidden_part));
  const bool plural_reason = reason.rfind("they ", 0) == 0;
  const bool pronoun_reason = plural_reason || reason.rfind("it ", 0) == 0;
  std::string text;
  if (family == "negation_before_part") {
    text = NegationBeforePart(t, &rng);
  } else if (family == "passive") {
    text = Passive(t, &rng);
  } else if (family == "list") {
    std::vector<std::string> allowed = t.targets;
    for (const std::string& p : facts.part_names) {
      if (p == d.request->forbidden_part) continue;
      const std::string m = PartMentions(category, p).front();
      if (std::find(allowed.begin(), allowed.end(), m) == allowed.end()) allowed.push_back(m);
    }
    text = List(t, allowed, &rng);
  } else if (family == "reason_first") {
    text = ReasonFirst(t, pronoun_reason, &rng);
  } else if (family == "coreference") {
    // "The pan itself" is the body: only when the body is not forbidden and is the target (or
    // no target is named); otherwise the coreference is "its".
    bool body_target = t.targets.empty();
    for (const std::string& p : d.target_parts) {
      body_target = body_target || IsBodyPart(category, p);
    }
    const bool itself = !IsBodyPart(category, d.request->forbidden_part) && body_target;
    text = Coreference(t, itself, PluralCategory(category), &rng);
  } else {
    text = Exclusive(t, &rng);
  }
  // A reason the family did not lead with goes at the end.
  if (family != "reason_first" && has_reason && text.back() == '.') {
    text = text.substr(0, text.size() - 1) + " because {reason}.";
  }
  // The reason and its pronoun are the part's, so they skip FixPronouns (which is the object's).
  text = FixPronouns(category, text);
  if (pronoun_reason) {  // "it is hot" about the part: "The handle is hot"
    text = Replace(text, "{reason_of_part}",
                   "The " + d.forbidden_mention + reason.substr(plural_reason ? 4 : 2));
    text = Replace(text, "{pronoun}", plural_reason ? "them" : "it");
  }
  return Replace(text, "{reason}", reason);
}

std::optional<WriterKind> ParseWriterKind(std::string_view name) {
  if (name == "template") return WriterKind::kTemplate;
  if (name == "families") return WriterKind::kFamilies;
  return std::nullopt;
}

SentenceWriter MakeWriter(WriterKind kind) {
  return kind == WriterKind::kFamilies ? SentenceWriter(FamilyWriter)
                                       : SentenceWriter(TemplateWriter);
}

namespace {
using GramSet = std::unordered_set<std::string>;
GramSet FourGrams(std::string_view text);
double Jaccard(const GramSet& ga, const GramSet& gb);
}  // namespace

NegGraspResult GenerateNegGrasp(const std::vector<NegatedRequest>& requests,
                                const NegGraspOptions& options) {
  NegGraspResult result;
  result.instructions.resize(requests.size());
  result.stats.requested = static_cast<int>(requests.size());
  const SentenceWriter writer = options.writer ? options.writer : SentenceWriter(TemplateWriter);
  const auto& expressions = AvoidanceExpressions();
  const int num_expr = static_cast<int>(expressions.size());
  std::vector<int> usage(num_expr, 0);
  // Accepted sentences per (category, forbidden part) group, as 4-gram word lists.
  std::map<std::pair<std::string, std::string>, std::vector<GramSet>> groups;

  // Random choice weighted towards rarely used expressions, among those still under the 25 %
  // cap of Appendix "Datasets" measured against the split size; the least used when none is.
  // Drops can still push a share over the cap: the final pass below enforces it exactly.
  const double cap_count = options.expression_cap * static_cast<double>(requests.size());
  auto pick_expression = [&](Rng* rng, int avoid) {
    std::vector<int> candidates;
    std::vector<double> weights;
    double total = 0.0;
    for (int e = 0; e < num_expr; ++e) {
      if (e == avoid) continue;
      if (usage[e] + 1 > cap_count) continue;
      candidates.push_back(e);
      weights.push_back(1.0 / (1.0 + usage[e]));
      total += weights.back();
    }
    if (candidates.empty()) {
      int best = avoid == 0 ? 1 : 0;
      for (int e = 0; e < num_expr; ++e) {
        if (e != avoid && usage[e] < usage[best]) best = e;
      }
      return best;
    }
    double x = rng->Real() * total;
    for (size_t k = 0; k < candidates.size(); ++k) {
      x -= weights[k];
      if (x <= 0.0) return candidates[k];
    }
    return candidates.back();
  };

  for (size_t i = 0; i < requests.size(); ++i) {
    const NegatedRequest& req = requests[i];
    Rng rng(options.seed * 0x100000001B3ull + i);
    const std::vector<std::string> mentions = PartMentions(req.facts.category, req.forbidden_part);
    int forbidden_idx = -1;
    for (size_t k = 0; k < req.facts.part_names.size(); ++k) {
      if (req.facts.part_names[k] == req.forbidden_part) forbidden_idx = static_cast<int>(k);
    }
    const bool want_reason = rng.Chance(options.reason_share);
    const std::vector<std::string> reasons = ReasonsFor(req.facts.category, req.forbidden_part);
    const bool want_target = rng.Chance(options.target_share);
    std::vector<std::string> targets;
    if (want_target) {
      for (int p : TargetParts(req.facts, forbidden_idx)) {
        targets.push_back(req.facts.part_names[p]);
      }
    }
    int expression = pick_expression(&rng, -1);
    auto& group = groups[{req.facts.category, req.forbidden_part}];

    for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
      // Every few attempts try another expression: its wording may be less crowded.
      if (attempt > 0 && attempt % std::max(1, options.max_attempts / 8) == 0) {
        expression = pick_expression(&rng, expression);
      }
      Directive d;
      d.request = &req;
      d.tone = rng.Pick(Tones());
      d.clause_order = rng.Pick(ClauseOrders());
      d.expression = expression;
      d.want_reason = want_reason;
      d.reason = want_reason ? rng.Pick(reasons) : "";
      d.target_parts = targets;
      d.forbidden_mention = ChooseMention(req.facts.category, req.forbidden_part, &rng);
      d.seed = rng.Next();
      std::optional<std::string> text = writer(d);
      ++result.stats.attempts;
      if (!text.has_value() || text->empty()) continue;
      std::vector<std::string> check = mentions;
      check.push_back(d.forbidden_mention);
      if (!HasExplicitNegativeNaming(*text, check)) {
        ++result.stats.rejected_filter;
        continue;
      }
      GramSet grams = FourGrams(*text);
      bool similar = false;
      for (const GramSet& other : group) {
        if (Jaccard(grams, other) > options.max_similarity) {
          similar = true;
          break;
        }
      }
      if (similar) {
        ++result.stats.rejected_similar;
        continue;
      }
      group.push_back(std::move(grams));
      ++usage[expression];
      NegatedInstruction out;
      out.text = *text;
      out.forbidden_part = req.forbidden_part;
      out.target_parts = targets;
      out.tone = d.tone;
      out.clause_order = d.clause_order;
      out.expression = expressions[expression].id;
      out.has_reason = want_reason;
      result.instructions[i] = std::move(out);
      break;
    }
    if (!result.instructions[i].has_value()) ++result.stats.dropped;
  }

  // Enforce the cap: drop the latest cases of an over-used expression (rare by construction).
  for (bool changed = true; changed;) {
    changed = false;
    int accepted = 0;
    for (const auto& r : result.instructions) accepted += r.has_value();
    if (accepted < 4) break;
    const double limit = options.expression_cap * accepted;
    for (int e = 0; e < num_expr && !changed; ++e) {
      if (usage[e] <= limit) continue;
      for (size_t i = result.instructions.size(); i-- > 0;) {
        if (result.instructions[i] && result.instructions[i]->expression == expressions[e].id) {
          result.instructions[i].reset();
          --usage[e];
          ++result.stats.rejected_cap;
          changed = true;
          break;
        }
      }
    }
  }
  for (const auto& r : result.instructions) result.stats.accepted += r.has_value();
  return result;
}

bool HasExplicitNegativeNaming(std::string_view text,
                               const std::vector<std::string>& part_mentions) {
  std::vector<std::vector<std::string>> parts;
  for (const auto& p : part_mentions) {
    std::vector<std::string> w = Words(p);
    if (!w.empty()) parts.push_back(std::move(w));
  }
  for (const std::string& clause : Clauses(text)) {
    const std::vector<std::string> words = Words(clause);
    if (FirstNegationCue(words).empty()) continue;
    for (const auto& p : parts) {
      if (ContainsSequence(words, p)) return true;
    }
  }
  return false;
}

namespace {
using GramSet = std::unordered_set<std::string>;
GramSet FourGrams(std::string_view text) {
  auto grams = [](std::string_view text) {
    const std::vector<std::string> w = Words(text);
    std::unordered_set<std::string> out;
    if (w.empty()) return out;
    if (w.size() < 4) {
      std::string all;
      for (const auto& x : w) all += x + " ";
      out.insert(all);
      return out;
    }
    for (size_t i = 0; i + 4 <= w.size(); ++i) {
      out.insert(w[i] + " " + w[i + 1] + " " + w[i + 2] + " " + w[i + 3]);
    }
    return out;
  };
  return grams(text);
}

double Jaccard(const GramSet& ga, const GramSet& gb) {
  if (ga.empty() && gb.empty()) return 1.0;
  if (ga.empty() || gb.empty()) return 0.0;
  size_t inter = 0;
  for (const auto& g : ga) inter += gb.count(g);
  const size_t uni = ga.size() + gb.size() - inter;
  return static_cast<double>(inter) / static_cast<double>(uni);
}
}  // namespace

double FourGramSimilarity(std::string_view a, std::string_view b) {
  return Jaccard(FourGrams(a), FourGrams(b));
}

}  // namespace negrasp::instructions
