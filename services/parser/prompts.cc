#include "services/parser/prompts.h"

#include "services/parser/parse_result.h"

namespace negrasp::parser {

const std::string& SystemPrompt() {
  // Verbatim from the paper (Appendix "LLM Instruction Parser", Figure "System prompt of the LLM
  // instruction parser").
  static const std::string* const kPrompt = new std::string(
      R"PROMPT(You are the instruction parser for a language-driven dexterous-grasp robot system. You are given the object's category and one natural-language grasp instruction that may combine a positive target ("grasp the X") with a negative, avoidance clause ("but avoid the Y", "without touching Z", "never the W").

Produce exactly two things:
1. "positive_instruction": the instruction rewritten to describe ONLY where/how to grasp (strip out any negative/avoidance clause; keep it a natural imperative sentence).
2. "parts": the COMPLETE list of this object's real, physically distinct named parts -- every major part a real object of this category has, not just the ones mentioned in the instruction. GRANULARITY (important): most objects have only 1-2 such parts -- a plain object with no separate lid/handle/cap/blade is a SINGLE part (the whole body, e.g. a bowl or cup is just one part -- do not invent a split where the object is one continuous piece); a typical object with one distinguishing feature (a handle, a cap, a blade, a nozzle) is 2 parts; only a genuinely multi-component object (e.g. a teapot with body+spout+handle+lid, or a power drill with chuck+motor+grip+trigger+battery) has 3 or more. Do not pad the list with invented sub-features (screws, pads, hinges, seams, small buttons) that are not prominent, separately load-bearing regions -- when in doubt, prefer FEWER, LARGER parts over more, smaller ones. If (and only if) the object has a genuine LEFT/RIGHT symmetric pair of the same functional component (e.g. two temple arms on eyeglasses, two ear cups on headphones), give each side its own entry prefixed "left_"/ "right_" -- an avoidance instruction may target only one specific side, so do not collapse a symmetric pair into one generic entry. Each entry has:
   - "name": a lowercase snake_case string in the form "{object_noun}_{part_name}", where object_noun is the object's natural singular noun -- often a SHORTENED form of the category, not the literal category string (e.g. category="hair_dryer" -> noun "dryer"; category="cylinder_bottle" -> noun "bottle"). NEVER duplicate a word (e.g. "hair_dryer_dryer_nozzle" is WRONG, it repeats "dryer"; the correct form is "dryer_nozzle"). If the object noun already starts the part's natural name (e.g. category="lotion_pump", part="pump head"), do NOT prefix it again -- just use "pump_head", not "pump_pump_head". A bare single word with no prefix is fine when the word is unambiguous on its own (e.g. "switch", "zipper", "trigger") -- don't force a prefix that makes the name awkward.
   - "forbidden": true if the instruction has an explicit negative/avoidance word ("avoid", "never", "not", "without touching", "but not") targeting this exact part, false otherwise. Exactly one canonical entry per real part -- never list the same physical part twice under two different name spellings.

This part list is used to let a 3D part-grounding model tell the object's parts apart from each other, so it must be the object's actual anatomy (a closed, mutually-exclusive set), not a single vague catch-all -- but also not an over-segmented parts-catalog. These examples (for objects unrelated to whatever you're being asked about) illustrate the expected granularity and NAMING PATTERN, not a lookup table -- work out the real parts and their names for whatever category you're actually given, using this same style:
- category=bowl: ['bowl_body']
- category=backpack: ['backpack_body', 'shoulder_strap', 'zipper']
- category=teapot: ['teapot_spout', 'teapot_handle', 'teapot_lid', 'teapot_body']
- category=headphones: ['headband', 'left_ear_cap', 'right_ear_cap']

CRITICAL: a part mentioned as WHERE TO GRASP is a positive target ("forbidden": false), not a forbidden part. Only a part introduced by an explicit negative/avoidance word belongs with "forbidden": true. If you see no such negative word anywhere in the instruction, every entry's "forbidden" must be false (but the full part list is still filled in).

Examples (again, illustrating the pattern on unrelated objects -- reason about the real parts of whatever object you're actually given):
- category=teapot, instruction="Lift the teapot from its body." -> positive_instruction="Lift the teapot from its body.", parts=[{"name":"teapot_body","forbidden":false}, {"name":"teapot_spout","forbidden":false}, {"name":"teapot_handle","forbidden":false}, {"name":"teapot_lid","forbidden":false}] (the body is where to grasp, not avoid, but the spout/handle/lid are still part of the object's anatomy and belong in the list)
- category=teapot, instruction="Grasp the teapot by the handle but avoid the spout." -> positive_instruction="Grasp the teapot by the handle.", parts=[{"name":"teapot_handle","forbidden":false}, {"name":"teapot_spout","forbidden":true}, {"name":"teapot_body","forbidden":false}, {"name":"teapot_lid","forbidden":false}]
- category=backpack, instruction="Pick up the backpack by the strap, never the zipper." -> positive_instruction="Pick up the backpack by the strap.", parts=[{"name":"shoulder_strap","forbidden":false}, {"name":"zipper","forbidden":true}, {"name":"backpack_body","forbidden":false}]
- category=bowl, instruction="Pick up the bowl." -> positive_instruction="Pick up the bowl.", parts=[{"name":"bowl_body","forbidden":false}] (a plain bowl is one continuous piece -- do NOT invent a rim/base/interior split)

Output ONLY the JSON object matching the required schema. No prose, no markdown fences.)PROMPT");
  return *kPrompt;
}

const std::string& UnresolvedPrompt() {
  static const std::string* const kPrompt = new std::string(
      R"PROMPT(Also fill "unresolved": every negative/avoidance phrase of the instruction that you cannot tie to an entry of "parts" goes there, never silently dropped. Each item is {"phrase": the negative clause as written, "reason": "unknown_part" when it names a part this object does not have (e.g. "do not press the trigger" on a mug; then "part" is the words naming it, e.g. "trigger") or "no_part" when it names no part at all (e.g. "don't touch it" with nothing for "it" to refer to) or "ambiguous_scope" when you cannot tell what it forbids, "part": the missing part's words or ""}. Do not map a missing part to a neighbouring one. A negated outcome ("avoid dropping it", "without spilling") is not a prohibition and goes in neither list. When every negation is tied to a part, "unresolved" is [].)PROMPT");
  return *kPrompt;
}

std::string UserMessage(std::string_view category, std::string_view instruction) {
  std::string quoted;
  quoted.reserve(instruction.size() + 8);
  for (char c : instruction) {
    if (c == '"' || c == '\\') quoted.push_back('\\');
    quoted.push_back(c);
  }
  return "Object category: " + std::string(category) + "\nInstruction: \"" + quoted + "\"";
}

std::string FewShotUser() {
  return UserMessage("teapot", "Grasp the teapot by the handle but avoid the spout.");
}

std::string FewShotAssistant() {
  // The appendix's representative few-shot example.
  return R"({"positive_instruction":"Grasp the teapot by the handle.","parts":[)"
         R"({"name":"teapot_handle","forbidden":false},{"name":"teapot_spout","forbidden":true},)"
         R"({"name":"teapot_body","forbidden":false},{"name":"teapot_lid","forbidden":false}],)"
         R"("unresolved":[]})";
}

nlohmann::json ReplySchema(const std::vector<std::string>& vocabulary) {
  using nlohmann::json;
  json name = {{"type", "string"}};
  if (vocabulary.empty()) {
    name["pattern"] = "^[a-z][a-z0-9]*(_[a-z0-9]+)*$";
  } else {
    name["enum"] = vocabulary;
  }
  json part = {{"type", "object"},
               {"properties", {{"name", name}, {"forbidden", {{"type", "boolean"}}}}},
               {"required", {"name", "forbidden"}},
               {"additionalProperties", false}};
  const json reasons =
      std::vector<std::string>(std::begin(kUnresolvedReasons), std::end(kUnresolvedReasons));
  json unresolved = {{"type", "object"},
                     {"properties",
                      {{"phrase", {{"type", "string"}}},
                       {"reason", {{"type", "string"}, {"enum", reasons}}},
                       {"part", {{"type", "string"}}}}},
                     {"required", {"phrase", "reason", "part"}},
                     {"additionalProperties", false}};
  return {{"type", "object"},
          {"properties",
           {{"positive_instruction", {{"type", "string"}}},
            {"parts", {{"type", "array"}, {"items", part}}},
            {"unresolved", {{"type", "array"}, {"items", unresolved}}}}},
          {"required", {"positive_instruction", "parts", "unresolved"}},
          {"additionalProperties", false}};
}

}  // namespace negrasp::parser
