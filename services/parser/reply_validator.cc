#include "services/parser/reply_validator.h"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/status/status_macros.h"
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

namespace {

using nlohmann::json;

// The top-level object: only the three fields, a string rewrite and a non-empty "parts" array.
absl::Status CheckFields(const json& doc, std::string* reason) {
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
  return absl::OkStatus();
}

// "parts": each a well-formed, snake_case name without repeated words, listed once and, for a
// known category, in its vocabulary.
absl::Status ReadParts(const json& parts, const ReplyContext& ctx, std::vector<PartFlag>* out,
                       std::string* reason) {
  for (size_t i = 0; i < parts.size(); ++i) {
    const json& p = parts[i];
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
    for (const PartFlag& earlier : *out) {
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
    out->push_back({name, p["forbidden"].get<bool>()});
  }
  return absl::OkStatus();
}

// "unresolved" may be absent (a server that ignores the schema); present, it is well-formed.
absl::Status ReadUnresolved(const json& doc, std::vector<UnresolvedNegation>* out,
                            std::string* reason) {
  if (!doc.contains("unresolved")) return absl::OkStatus();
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
    out->push_back({u["phrase"].get<std::string>(), why, u.value("part", std::string())});
  }
  return absl::OkStatus();
}

// Unknown category: a forbidden part must be one the instruction names.
absl::Status CheckForbiddenNamed(const ReplyContext& ctx, const std::vector<PartFlag>& parts,
                                 std::string* reason) {
  if (!ctx.vocabulary.empty()) return absl::OkStatus();
  const std::string text = Lower(ctx.instruction);
  for (const PartFlag& p : parts) {
    if (!p.forbidden) continue;
    bool named = false;
    for (absl::string_view w : absl::StrSplit(p.name, '_', absl::SkipEmpty())) {
      if (w.size() >= 3 && text.find(std::string(w)) != std::string::npos) named = true;
    }
    if (!named) {
      return Fail(reason, "forbidden_unnamed",
                  absl::StrCat("forbidden part \"", p.name, "\" is not named in the instruction"));
    }
  }
  return absl::OkStatus();
}

// The rewrite is not blank and carries no avoidance cue. `*rewrite` gets it without its leading
// blanks.
absl::Status CheckRewrite(const std::string& positive_instruction, std::string* rewrite,
                          std::string* reason) {
  *rewrite = positive_instruction;
  rewrite->erase(0, rewrite->find_first_not_of(" \t"));
  if (rewrite->empty()) {
    return Fail(reason, "empty_rewrite", "\"positive_instruction\" must not be empty");
  }
  const std::string cue = FindNegationCue(*rewrite);
  if (!cue.empty()) {
    return Fail(reason, "negation_in_rewrite",
                absl::StrCat("\"positive_instruction\" still contains the avoidance cue \"", cue,
                             "\"; strip every avoidance clause"));
  }
  return absl::OkStatus();
}

// Never silently: a negation the cue finder sees must end up forbidden or unresolved, unless
// the rule parser too finds no prohibition in it (an outcome: "avoid dropping it").
absl::Status CheckNegationKept(const ValidatedReply& reply, const ReplyContext& ctx,
                               std::string* reason) {
  const bool forbids = std::any_of(reply.parts.begin(), reply.parts.end(),
                                   [](const PartFlag& p) { return p.forbidden; });
  const std::string instruction_cue = FindNegationCue(ctx.instruction);
  if (forbids || !reply.unresolved.empty() || instruction_cue.empty()) return absl::OkStatus();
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
  return absl::OkStatus();
}

// A part the rule parser reads as where to grasp, in the instruction or the rewrite, is not
// forbidden.
absl::Status CheckTargetsAllowed(const std::vector<PartFlag>& parts, const ReplyContext& ctx,
                                 const std::string& rewrite, std::string* reason) {
  if (ctx.rules == nullptr) return absl::OkStatus();
  std::vector<std::string> targets = ctx.rules->TargetParts(ctx.category, ctx.instruction);
  for (std::string& t : ctx.rules->TargetParts(ctx.category, rewrite)) {
    targets.push_back(std::move(t));
  }
  for (const PartFlag& p : parts) {
    if (p.forbidden && std::find(targets.begin(), targets.end(), p.name) != targets.end()) {
      return Fail(
          reason, "forbidden_target",
          absl::StrCat("\"", p.name, "\" is named as where to grasp, so it must not be forbidden"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<ValidatedReply> ValidateReply(std::string_view content, const ReplyContext& ctx,
                                             std::string* reason) {
  json doc = json::parse(content.begin(), content.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) {
    return Fail(reason, "invalid_json", "the reply is not valid JSON; return only the JSON object");
  }
  RETURN_IF_ERROR(CheckFields(doc, reason));
  ValidatedReply out;
  out.positive_instruction = doc["positive_instruction"].get<std::string>();
  RETURN_IF_ERROR(ReadParts(doc["parts"], ctx, &out.parts, reason));
  RETURN_IF_ERROR(ReadUnresolved(doc, &out.unresolved, reason));
  RETURN_IF_ERROR(CheckForbiddenNamed(ctx, out.parts, reason));
  std::string rewrite;
  RETURN_IF_ERROR(CheckRewrite(out.positive_instruction, &rewrite, reason));
  RETURN_IF_ERROR(CheckNegationKept(out, ctx, reason));
  RETURN_IF_ERROR(CheckTargetsAllowed(out.parts, ctx, rewrite, reason));
  return out;
}

}  // namespace negrasp::parser
