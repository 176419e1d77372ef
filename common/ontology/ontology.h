#pragma once
// The category ontology: every object category negrasp knows, its parts named
// `{object_noun}_{part}` in snake_case (the parser appendix's naming rule), and the synonyms a
// person uses for each part. One source of truth shared by the procedural objects, the dataset
// and instruction generators, the rule parser and the grounding service.
//
//   const CategorySpec* mug = FindCategory("mug");
//   mug->parts[1].name == "mug_handle"; mug->parts[1].display == "handle".
//
// Not a parser: matching free text against these names lives in services/parser.

#include <string>
#include <string_view>
#include <vector>

namespace negrasp::ontology {

struct PartSpec {
  std::string name;                   // snake_case label, e.g. "mug_handle".
  std::string display;                // words used in prompt B, e.g. "handle".
  std::vector<std::string> synonyms;  // lower-case phrases, display first, e.g. {"handle", "grip"}.
  // "left"/"right" for a bilateral component split by side, empty otherwise.
  std::string side;
};

struct CategorySpec {
  std::string name;     // snake_case category id, e.g. "frying_pan".
  std::string display;  // e.g. "frying pan"; prompt B says "Grasp the {display} by ...".
  std::string noun;     // shortened object noun of part names, e.g. "pan".
  std::vector<std::string> aliases;  // other words for the object, e.g. {"pan", "skillet"}.
  std::vector<PartSpec> parts;
};

// All categories, in a fixed order (index = category id in datasets).
const std::vector<CategorySpec>& Categories();

// Looks a category up by name, display name or alias (case-insensitive, spaces or underscores).
// Returns nullptr when unknown.
const CategorySpec* FindCategory(std::string_view name_or_alias);

// Index of `category` in Categories(), or -1.
int CategoryIndex(std::string_view name);

// Index of the part named `part_name` (exact snake_case) within `category`, or -1.
int PartIndex(const CategorySpec& category, std::string_view part_name);

// Prompt B of the paper (Sec. 3.2): "Grasp the {category} by the {part}", affirmative on purpose.
std::string PromptB(const CategorySpec& category, const PartSpec& part);
// Same, for a category or part the ontology does not know (names as given, underscores → spaces).
std::string PromptB(std::string_view category, std::string_view part_name);

// Lower-cases and turns runs of spaces, hyphens and underscores into one underscore.
std::string NormalizeName(std::string_view text);

}  // namespace negrasp::ontology
