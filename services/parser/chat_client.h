#pragma once
// ChatClient: one OpenAI-compatible chat-completions request over HTTP (libcurl), with
// structured output (docs/reference.md, Serving):
//
//   "response_format": {"type": "json_schema",
//                       "json_schema": {"name": ..., "schema": ..., "strict": true}}
//
//   ASSIGN_OR_RETURN(auto client, ChatClient::Create(options));
//   ASSIGN_OR_RETURN(std::string content, client->Complete(request));  // the message text
//
// Flavors, for servers whose native forms differ (--llm_flavor):
//   openai   POST {base}/chat/completions, `Authorization: Bearer {key}`, response_format as
//            above; reply choices[0].message.content (a `refusal` is an error).
//   vllm     the same route and body. vLLM enforces response_format json_schema with its
//            structured-output backend; the old `guided_json` extra is ignored from v0.12 on,
//            so it is never sent. No key unless the server was started with --api-key.
//   llamacpp the same route; llama-server turns the schema into a grammar (it ignores
//            `strict`), and the body adds `cache_prompt: true` so the long system prompt's KV
//            cache is reused across requests. `model` is optional (one model per server).
//   ollama   POST {base}/api/chat (the native route; base without /v1), body
//            {model, messages, stream: false, format: <schema>, options: {temperature,
//            num_predict}}; reply message.content.
// Errors: DEADLINE_EXCEEDED on timeout, UNAVAILABLE for connection failures, HTTP errors and
// unreadable envelopes. Thread-safe: every call uses its own curl handle.

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace negrasp::parser {

enum class LlmFlavor { kOpenAi, kVllm, kLlamaCpp, kOllama };

// The API key: the contents of `file` when it is non-empty (NOT_FOUND if unreadable), else the
// environment variable named `env_var` ("" when unset). Surrounding whitespace is trimmed. Keys
// never come from flag values, so they stay out of process listings and logs.
absl::StatusOr<std::string> LoadApiKey(std::string_view env_var, std::string_view file);
absl::StatusOr<LlmFlavor> ParseLlmFlavor(std::string_view name);
const char* LlmFlavorName(LlmFlavor flavor);

struct ChatMessage {
  std::string role;  // "system", "user" or "assistant".
  std::string content;
};

struct ChatClientOptions {
  std::string base_url;  // e.g. "http://127.0.0.1:8080/v1" (ollama: "http://127.0.0.1:11434").
  std::string model;
  std::string api_key;  // from an environment variable or a file, never a flag.
  LlmFlavor flavor = LlmFlavor::kOpenAi;
  absl::Duration timeout = absl::Seconds(20);  // whole request.
  absl::Duration connect_timeout = absl::Seconds(2);
  int max_tokens = 1024;
};

struct ChatRequest {
  std::vector<ChatMessage> messages;
  double temperature = 0.0;
  nlohmann::json schema;    // the reply's JSON schema.
  std::string schema_name;  // response_format.json_schema.name.
  // Shorter limit for this call (e.g. the caller's deadline); InfiniteDuration = options.timeout.
  absl::Duration timeout = absl::InfiniteDuration();
};

class ChatClient {
 public:
  static absl::StatusOr<std::unique_ptr<ChatClient>> Create(ChatClientOptions options);
  ChatClient(const ChatClient&) = delete;
  ChatClient& operator=(const ChatClient&) = delete;

  // The assistant message's content.
  absl::StatusOr<std::string> Complete(const ChatRequest& request) const;

  // The request body and URL this flavor sends (exposed for tests and logs).
  nlohmann::json Body(const ChatRequest& request) const;
  std::string Url() const;
  const ChatClientOptions& options() const { return options_; }

 private:
  explicit ChatClient(ChatClientOptions options) : options_(std::move(options)) {}
  absl::StatusOr<std::string> ContentOf(const std::string& body) const;

  const ChatClientOptions options_;
};

}  // namespace negrasp::parser
