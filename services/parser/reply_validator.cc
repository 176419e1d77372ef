#include "services/parser/reply_validator.h"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "services/parser/negation_cues.h"

namespace negrasp::parser {
namespace {

absl::Status Fail(std::string* reason, const char* label, std::string message) {
  if (reason != nullptr) *reason = label;
  return absl::InvalidArgumentError(std::move(message));
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

bool IsSnakeCase(std::string_view name) {
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  char prev = 0;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok || (c == '_' && prev == '_')) return false;
    prev = c;
  }
  return name.back() != '_';
}

std::string RepeatedWord(std::string_view name) {
  std::vector<std::string> seen;
  for (absl::string_view w :
       absl::StrSplit(absl::string_view(name.data(), name.size()), '_', absl::SkipEmpty())) {
    if (std::find(seen.begin(), seen.end(), w) != seen.end()) return std::string(w);
    seen.emplace_back(w);
  }
  return "";
}

absl::StatusOr<ValidatedReply> ValidateReply(std::string_view content, const ReplyContext& ctx,
                                             std::string* reason) {
  using nlohmann::json;
  json doc = json::parse(content.begin(), content.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) {
    return Fail(reason, "invalid_json", "the reply is not valid JSON; return only the JSON object");
  }
  if (!doc.is_object()) return Fail(reason, "schema", "the reply must be a JSON object");
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() != "positive_instruction" && it.key() != "parts" && it.key() != "unresolved") {
      return Fail(reason, "schema", absl::StrCat("unexpected field \"", it.key(), "\""));
    }
  }
  if (!doc.contains("positive_instruction") || !doc["positive_instruction"].is_string()) {
    return Fail(reason, "schema", "\"positive_instruction\" must be a string");
  }
  if (!doc.contains("parts") || !doc["parts"].is_array() || doc["parts"].empty()) {
    return Fail(reason, "schema", "\"parts\" must be a non-empty array");
  }
  ValidatedReply out;
  out.positive_instruction = doc["positive_instruction"].get<std::string>();
  for (size_t i = 0; i < doc["parts"].size(); ++i) {
    const json& p = doc["parts"][i];
    const std::string where = absl::StrCat("parts[", i, "]");
    if (!p.is_object() || !p.contains("name") || !p["name"].is_string() ||
        !p.contains("forbidden") || !p["forbidden"].is_boolean() || p.size() != 2) {
      return Fail(reason, "schema",
                  absl::StrCat(where, " must be {\"name\": string, \"forbidden\": boolean}"));
    }
    const std::string name = p["name"].get<std::string>();
    if (!IsSnakeCase(name)) {
      return Fail(reason, "not_snake_case",
                  absl::StrCat(where, ".name \"", name, "\" is not lowercase snake_case"));
    }
    const std::string repeated = RepeatedWord(name);
    if (!repeated.empty()) {
      return Fail(reason, "repeated_word",
                  absl::StrCat(where, ".name \"", name, "\" repeats the word \"", repeated, "\""));
    }
    for (const PartFlag& earlier : out.parts) {
      if (earlier.name == name) {
        return Fail(reason, "duplicate_part",
                    absl::StrCat(where, ".name \"", name, "\" is listed twice"));
      }
    }
    if (!ctx.vocabulary.empty() &&
        std::find(ctx.vocabulary.begin(), ctx.vocabulary.end(), name) == ctx.vocabulary.end()) {
      return Fail(reason, "unknown_part",
                  absl::StrCat(where, ".name \"", name, "\" is not a part of ", ctx.category,
                               "; use only: ", absl::StrJoin(ctx.vocabulary, ", ")));
    }
    out.parts.push_back({name, p["forbidden"].get<bool>()});
  }
  // "unresolved" may be absent (a server that ignores the schema); present, it is well-formed.
  if (doc.contains("unresolved")) {
    const json& list = doc["unresolved"];
    if (!list.is_array()) return Fail(reason, "schema", "\"unresolved\" must be an array");
    for (size_t i = 0; i < list.size(); ++i) {
      const json& u = list[i];
      const std::string where = absl::StrCat("unresolved[", i, "]");
      const bool shape = u.is_object() && u.contains("phrase") && u["phrase"].is_string() &&
                         u.contains("reason") && u["reason"].is_string() &&
                         (!u.contains("part") || u["part"].is_string());
      if (!shape) {
        return Fail(reason, "schema",
                    absl::StrCat(where,
                                 " must be {\"phrase\": string, \"reason\": string, "
                                 "\"part\": string}"));
      }
      const std::string why = u["reason"].get<std::string>();
      if (std::find(std::begin(kUnresolvedReasons), std::end(kUnresolvedReasons), why) ==
          std::end(kUnresolvedReasons)) {
        return Fail(reason, "schema",
                    absl::StrCat(where, ".reason \"", why, "\" must be one of ",
                                 absl::StrJoin(kUnresolvedReasons, ", ")));
      }
      out.unresolved.push_back(
          {u["phrase"].get<std::string>(), why, u.value("part", std::string())});
    }
  }
  // Unknown category: a forbidden part must be one the instruction names.
  if (ctx.vocabulary.empty()) {
    const std::string text = Lower(ctx.instruction);
    for (const PartFlag& p : out.parts) {
      if (!p.forbidden) continue;
      bool named = false;
      for (absl::string_view w : absl::StrSplit(p.name, '_', absl::SkipEmpty())) {
        if (w.size() >= 3 && text.find(std::string(w)) != std::string::npos) named = true;
      }
      if (!named) {
        return Fail(
            reason, "forbidden_unnamed",
            absl::StrCat("forbidden part \"", p.name, "\" is not named in the instruction"));
      }
    }
  }
  std::string rewrite = out.positive_instruction;
  rewrite.erase(0, rewrite.find_first_not_of(" \t"));
  if (rewrite.empty()) {
    return Fail(reason, "empty_rewrite", "\"positive_instruction\" must not be empty");
  }
  const std::string cue = FindNegationCue(rewrite);
  if (!cue.empty()) {
    return Fail(reason, "negation_in_rewrite",
                absl::StrCat("\"positive_instruction\" still contains the avoidance cue \"", cue,
                             "\"; strip every avoidance clause"));
  }
  // Never silently: a negation the cue finder sees must end up forbidden or unresolved, unless
  // the rule parser too finds no prohibition in it (an outcome: "avoid dropping it").
  const bool forbids = std::any_of(out.parts.begin(), out.parts.end(),
                                   [](const PartFlag& p) { return p.forbidden; });
  const std::string instruction_cue = FindNegationCue(ctx.instruction);
  if (!forbids && out.unresolved.empty() && !instruction_cue.empty()) {
    bool prohibition = true;
    if (ctx.rules != nullptr) {
      absl::StatusOr<ParseResult> rules = ctx.rules->Parse(ctx.category, ctx.instruction);
      prohibition = rules.ok() && (!rules->ForbiddenParts().empty() || !rules->unresolved.empty());
    }
    if (prohibition) {
      return Fail(reason, "negation_dropped",
                  absl::StrCat("the instruction holds the negation \"", instruction_cue,
                               "\" but no part is forbidden and \"unresolved\" is empty; forbid "
                               "the part it names, or list the phrase in \"unresolved\""));
    }
  }
  if (ctx.rules != nullptr) {
    std::vector<std::string> targets = ctx.rules->TargetParts(ctx.category, ctx.instruction);
    for (std::string& t : ctx.rules->TargetParts(ctx.category, rewrite)) {
      targets.push_back(std::move(t));
    }
    for (const PartFlag& p : out.parts) {
      if (p.forbidden && std::find(targets.begin(), targets.end(), p.name) != targets.end()) {
        return Fail(reason, "forbidden_target",
                    absl::StrCat("\"", p.name,
                                 "\" is named as where to grasp, so it must not be forbidden"));
      }
    }
  }
  return out;
}

}  // namespace negrasp::parser
