#include "services/parser/rule_parser.h"

#include <algorithm>

#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/ontology/ontology.h"
#include "services/parser/rules/analysis.h"
#include "services/parser/rules/lexicon.h"

namespace negrasp::parser {
namespace {

using ontology::CategorySpec;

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
  std::vector<rules::CategoryLexicon> known;  // parallel to ontology::Categories().
  rules::CategoryLexicon generic;

  const rules::CategoryLexicon& For(const CategorySpec* spec) const {
    if (spec == nullptr) return generic;
    return known[ontology::CategoryIndex(spec->name)];
  }
};

RuleParser::RuleParser() : lexicons_(std::make_unique<Lexicons>()) {
  for (const CategorySpec& c : ontology::Categories()) {
    lexicons_->known.push_back(rules::BuildKnownLexicon(c));
  }
  lexicons_->generic = rules::BuildGenericLexicon();
}

RuleParser::~RuleParser() = default;

absl::StatusOr<ParseResult> RuleParser::Parse(std::string_view category,
                                              std::string_view instruction) const {
  const CategorySpec* spec = ontology::FindCategory(category);
  rules::Analysis analysis(lexicons_->For(spec), category, instruction);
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
  rules::Analysis analysis(lexicons_->For(spec), category, text);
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
