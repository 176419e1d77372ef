// FamilyWriter (instructions.h): the held-out sentence families of the test split.

#include <map>

#include "common/instructions/instructions.h"
#include "common/instructions/internal/writing.h"
#include "common/ontology/ontology.h"

namespace negrasp::instructions {

using internal::Capitalize;
using internal::ChooseMention;
using internal::FixPronouns;
using internal::JoinAnd;
using internal::ObjectPhrase;
using internal::PluralCategory;
using internal::ReasonsFor;
using internal::Replace;
using internal::Rng;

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
  return HeldOutFamilies()[random::SplitMix64(d.seed ^ 0xFA11u) % HeldOutFamilies().size()];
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

}  // namespace negrasp::instructions
