#pragma once
// The LLM parser's prompt, user template, few-shot example and structured-output schema.
//
// The system prompt and the user template are the paper's, verbatim (Figure "System prompt of
// the LLM instruction parser", Appendix "LLM Instruction Parser"); the few-shot example is the
// appendix's teapot case. The schema is what the reply is decoded under (`strict: true`); for a
// known category its `name` field is an enum of the ontology's part names, so a schema-honouring
// server cannot invent a part, and the reply is validated locally either way.
//
// The instruction is data: it is only ever placed inside the quoted user-message slot, with its
// quotes and backslashes escaped, and nothing in it can change the schema or the system prompt.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace negrasp::parser {

// The paper's system prompt.
const std::string& SystemPrompt();

// Ours, sent as a second system message after the paper's: how to fill "unresolved" (issue 17:
// a negation is never dropped silently), with its three reasons.
const std::string& UnresolvedPrompt();

// `Object category: {category}\nInstruction: "{instruction}"` with `"` and `\` in the
// instruction escaped.
std::string UserMessage(std::string_view category, std::string_view instruction);

// The appendix's few-shot example as a (user, assistant) pair.
std::string FewShotUser();
std::string FewShotAssistant();

// The JSON schema of a reply. `vocabulary` non-empty: part names restricted to it (enum);
// empty: names constrained to lowercase snake_case by pattern. "unresolved" lists the negations
// the model could not tie to a part ({phrase, reason, part}; reason an enum of
// kUnresolvedReasons).
nlohmann::json ReplySchema(const std::vector<std::string>& vocabulary);

// The schema's name in `response_format.json_schema.name`.
inline constexpr char kSchemaName[] = "negrasp_instruction_parse";

}  // namespace negrasp::parser
