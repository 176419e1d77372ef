#include "common/instructions/instructions.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "common/instructions/internal/writing.h"
#include "common/ontology/ontology.h"
#include "common/text/negation_vocabulary.h"

namespace negrasp::instructions {

using internal::Capitalize;
using internal::ChooseMention;
using internal::FixPronouns;
using internal::IntentTail;
using internal::JoinAnd;
using internal::ObjectPhrase;
using internal::Replace;
using internal::Rng;
using internal::TargetParts;
using text::CueRole;
using text::IsNegative;
using text::NegationCue;
using text::NegationCueTable;

namespace {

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
  static const std::map<std::string, ToneStyle>* const kStyles =
      new std::map<std::string, ToneStyle>{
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
            {{"{S}!", 0}, {"Carefully {s}.", 2}, {"Listen: {s}.", 0}, {"Important: {s}.", 0}}}},
          {"technical",
           {{"execute a grasp on", "perform a grasp of", "establish a grasp on", "acquire"},
            {{"{S}.", 0}, {"Task: {s}.", 0}, {"Instruction: {s}.", 0}},
            true}},
      };
  auto it = kStyles->find(tone);
  return it != kStyles->end() ? it->second : kStyles->at("plain");
}

// "hold the mug by its body with the thumb and index finger" (no final punctuation).
std::string GraspClause(const ToneStyle& style, const std::string& verb, const std::string& obj,
                        const std::vector<std::string>& target_mentions, const std::string& fingers,
                        Rng* rng) {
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
  static const std::vector<AvoidanceExpression>* const kExpr = new std::vector<AvoidanceExpression>{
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
  // The shared table's negative phrases (common/text/negation_vocabulary.h).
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
  static const std::vector<std::string> kVerbs = {"grasp", "pick up", "hold",
                                                  "grip",  "take",    "grab"};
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

namespace {

// The template writer's grasp clause: object, verb, the targets' mentions (into
// *target_mentions), sometimes the fingers, and for two-clause orders sometimes an intent tail.
std::string TemplateGrasp(const Directive& d, const ToneStyle& style, const std::string& obj,
                          const std::string& verb, std::vector<std::string>* target_mentions,
                          Rng* rng) {
  const GraspFacts& facts = d.request->facts;
  std::vector<int> target_idx;
  for (const auto& t : d.target_parts) {
    target_mentions->push_back(ChooseMention(facts.category, t, rng));
    for (size_t k = 0; k < facts.part_names.size(); ++k) {
      if (facts.part_names[k] == t) target_idx.push_back(static_cast<int>(k));
    }
  }
  std::string fingers;
  if (!target_idx.empty() && rng->Chance(0.5)) fingers = FingerPhrase(facts, target_idx);
  std::string grasp = GraspClause(style, verb, obj, *target_mentions, fingers, rng);
  // Intent tails read badly before an embedded prohibition, so only the two-clause orders get one.
  if (d.clause_order != "negation_only" && rng->Chance(0.3)) {
    const std::string tail = IntentTail(rng->Pick(Intents()), rng);
    if (tail.find(verb) == std::string::npos) grasp += tail;  // no "lift it to lift it up"
  }
  return FixPronouns(facts.category, grasp);
}

// Fills "{part}" of a template with the directive's mention ("the {part}" as `part_np`).
struct PartFill {
  const std::string& category;
  std::string part_np;
  const std::string& mention;
  std::string operator()(const std::string& tmpl) const {
    std::string s = FixPronouns(category, Replace(tmpl, "the {part}", part_np));
    return Replace(s, "{part}", mention);
  }
};

// The sentence body in the directive's clause order; *body_kind as Wrap::needs reads it (0
// other, 1 imperative, 2 grasp verb first).
std::string TemplateBody(const Directive& d, const AvoidanceExpression& expr, const PartFill& fill,
                         const std::string& grasp, const std::string& reason_tail, bool has_targets,
                         int* body_kind, Rng* rng) {
  if (d.clause_order == "negation_first") {
    std::string neg;
    std::string join;
    if (expr.id == "without_touching") {
      neg = fill(rng->Pick(expr.embedded));
      join = ", ";
    } else if (expr.id == "except") {
      neg = fill("except for the {part}");
      join = rng->Chance(0.5) ? ", " : ", feel free to ";
    } else {
      neg = fill(rng->Pick(expr.clauses));
      static const std::vector<std::string> kJoin = {"; ", ", and ", ": ", " - "};
      join = rng->Pick(kJoin);
      if (has_targets && rng->Chance(0.3)) join = ". Instead, ";
    }
    static const std::set<std::string> kNotImperative = {"the", "your", "its", "without", "except"};
    *body_kind = kNotImperative.count(neg.substr(0, neg.find(' '))) ? 0 : 1;
    if (!reason_tail.empty() && reason_tail[0] == ';') {
      return neg + " (" + reason_tail.substr(2) + ")" + join + grasp;
    }
    return neg + reason_tail + join + grasp;
  }
  *body_kind = 2;
  if (d.clause_order == "negation_only") {
    const std::string embedded = fill(rng->Pick(expr.embedded));
    const std::string first_word = embedded.substr(0, embedded.find(' '));
    const bool gerund =
        first_word.size() > 3 && first_word.compare(first_word.size() - 3, 3, "ing") == 0;
    return grasp + (gerund ? ", " : " ") + embedded + reason_tail;
  }
  // negation_last
  static const std::vector<std::string> kJoin = {", but ", "; ", ", and ", " but ", ". Also, "};
  std::string join = rng->Pick(kJoin);
  return grasp + join + fill(rng->Pick(expr.clauses)) + reason_tail;
}

// The body in one of the tone's wraps that suits it.
std::string WrapInTone(const ToneStyle& style, const std::string& body, int body_kind, Rng* rng) {
  std::vector<const Wrap*> wraps;
  for (const Wrap& w : style.wraps) {
    if (w.needs == 0 || (w.needs == 1 && body_kind >= 1) || (w.needs == 2 && body_kind == 2)) {
      wraps.push_back(&w);
    }
  }
  const Wrap* wrap = wraps[rng->Uniform(wraps.size())];
  // A question wrap around two sentences ("... Also, ...?") reads wrongly: fall back to a plain
  // one.
  if (wrap->pattern.back() == '?' && body.find(". ") != std::string::npos) wrap = wraps[0];
  std::string text = Replace(wrap->pattern, "{S}", Capitalize(body));
  text = Replace(text, "{s}", body);
  return Capitalize(text);
}

}  // namespace

std::optional<std::string> TemplateWriter(const Directive& d) {
  if (d.request == nullptr) return std::nullopt;
  Rng rng(d.seed);
  const auto& expressions = AvoidanceExpressions();
  if (d.expression < 0 || d.expression >= static_cast<int>(expressions.size())) {
    return std::nullopt;
  }
  const AvoidanceExpression& expr = expressions[d.expression];
  const std::string& category = d.request->facts.category;
  const ToneStyle& style = Style(d.tone);
  const std::string obj = ObjectPhrase(category, &rng);
  const std::string verb = rng.Pick(style.verbs);
  std::vector<std::string> target_mentions;
  const std::string grasp = TemplateGrasp(d, style, obj, verb, &target_mentions, &rng);
  const PartFill fill{category, (rng.Chance(0.2) ? "its " : "the ") + std::string("{part}"),
                      d.forbidden_mention};
  const std::string reason_tail = [&]() -> std::string {
    if (!d.want_reason || d.reason.empty()) return "";
    static const std::vector<std::string> kJoin = {" because ", " since ", " as ", "; "};
    return rng.Pick(kJoin) + d.reason;
  }();
  int body_kind = 0;
  const std::string body =
      TemplateBody(d, expr, fill, grasp, reason_tail, !target_mentions.empty(), &body_kind, &rng);
  return WrapInTone(style, body, body_kind, &rng);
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

}  // namespace negrasp::instructions
