#include "services/parser/chat_client.h"

#include <curl/curl.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"

namespace negrasp::parser {
namespace {

size_t AppendBody(char* data, size_t size, size_t count, void* user) {
  static_cast<std::string*>(user)->append(data, size * count);
  return size * count;
}

void GlobalInit() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

std::string Snippet(const std::string& s) { return s.size() <= 200 ? s : s.substr(0, 200) + "..."; }

}  // namespace

absl::StatusOr<std::string> LoadApiKey(std::string_view env_var, std::string_view file) {
  if (!file.empty()) {
    std::ifstream in{std::string(file)};
    if (!in) {
      return absl::NotFoundError(absl::StrCat("llm_api_key_file: cannot read ", std::string(file)));
    }
    std::stringstream ss;
    ss << in.rdbuf();
    return std::string(absl::StripAsciiWhitespace(ss.str()));
  }
  if (env_var.empty()) return std::string();
  const char* value = std::getenv(std::string(env_var).c_str());
  return value == nullptr ? std::string() : std::string(absl::StripAsciiWhitespace(value));
}

absl::StatusOr<LlmFlavor> ParseLlmFlavor(std::string_view name) {
  if (name == "openai") return LlmFlavor::kOpenAi;
  if (name == "vllm") return LlmFlavor::kVllm;
  if (name == "llamacpp") return LlmFlavor::kLlamaCpp;
  if (name == "ollama") return LlmFlavor::kOllama;
  return absl::InvalidArgumentError(absl::StrCat(
      "llm_flavor: must be openai, vllm, llamacpp or ollama (got \"", std::string(name), "\")"));
}

const char* LlmFlavorName(LlmFlavor flavor) {
  switch (flavor) {
    case LlmFlavor::kOpenAi:
      return "openai";
    case LlmFlavor::kVllm:
      return "vllm";
    case LlmFlavor::kLlamaCpp:
      return "llamacpp";
    case LlmFlavor::kOllama:
      return "ollama";
  }
  return "openai";
}

absl::StatusOr<std::unique_ptr<ChatClient>> ChatClient::Create(ChatClientOptions options) {
  if (options.base_url.rfind("http://", 0) != 0 && options.base_url.rfind("https://", 0) != 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "llm_base_url: must start with http:// or https:// (got \"", options.base_url, "\")"));
  }
  while (!options.base_url.empty() && options.base_url.back() == '/') options.base_url.pop_back();
  GlobalInit();
  return std::unique_ptr<ChatClient>(new ChatClient(std::move(options)));
}

std::string ChatClient::Url() const {
  return options_.base_url +
         (options_.flavor == LlmFlavor::kOllama ? "/api/chat" : "/chat/completions");
}

nlohmann::json ChatClient::Body(const ChatRequest& request) const {
  using nlohmann::json;
  json messages = json::array();
  for (const ChatMessage& m : request.messages) {
    messages.push_back({{"role", m.role}, {"content", m.content}});
  }
  json body;
  if (!options_.model.empty()) body["model"] = options_.model;
  body["messages"] = messages;
  if (options_.flavor == LlmFlavor::kOllama) {
    body["stream"] = false;
    body["format"] = request.schema;
    body["options"] = {{"temperature", request.temperature}, {"num_predict", options_.max_tokens}};
    return body;
  }
  body["temperature"] = request.temperature;
  body["max_tokens"] = options_.max_tokens;
  body["response_format"] = {
      {"type", "json_schema"},
      {"json_schema",
       {{"name", request.schema_name}, {"schema", request.schema}, {"strict", true}}}};
  if (options_.flavor == LlmFlavor::kLlamaCpp) body["cache_prompt"] = true;
  return body;
}

absl::StatusOr<std::string> ChatClient::ContentOf(const std::string& body) const {
  using nlohmann::json;
  json doc = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) {
    return absl::UnavailableError(absl::StrCat("llm: reply envelope is not JSON: ", Snippet(body)));
  }
  const json* message = nullptr;
  if (options_.flavor == LlmFlavor::kOllama) {
    if (doc.contains("message") && doc["message"].is_object()) message = &doc["message"];
  } else if (doc.contains("choices") && doc["choices"].is_array() && !doc["choices"].empty() &&
             doc["choices"][0].is_object() && doc["choices"][0].contains("message") &&
             doc["choices"][0]["message"].is_object()) {
    message = &doc["choices"][0]["message"];
    const json& choice = doc["choices"][0];
    if (choice.contains("finish_reason") && choice["finish_reason"].is_string() &&
        choice["finish_reason"] == "length") {
      return absl::UnavailableError("llm: reply truncated (finish_reason length)");
    }
  }
  if (message == nullptr) {
    return absl::UnavailableError(
        absl::StrCat("llm: reply envelope has no message: ", Snippet(body)));
  }
  if (message->contains("refusal") && (*message)["refusal"].is_string()) {
    return absl::UnavailableError(
        absl::StrCat("llm: refused: ", Snippet((*message)["refusal"].get<std::string>())));
  }
  if (!message->contains("content") || !(*message)["content"].is_string()) {
    return absl::UnavailableError("llm: reply message has no content");
  }
  return (*message)["content"].get<std::string>();
}

absl::StatusOr<std::string> ChatClient::Complete(const ChatRequest& request) const {
  const absl::Duration timeout = std::min(options_.timeout, request.timeout);
  if (timeout <= absl::ZeroDuration()) {
    return absl::DeadlineExceededError("llm: no time left before the deadline");
  }
  CURL* curl = curl_easy_init();
  if (curl == nullptr) return absl::InternalError("llm: curl_easy_init failed");
  const std::string url = Url();
  // Replace, never throw, on bytes that are not UTF-8 (a model reply echoed back on a retry).
  const std::string payload =
      Body(request).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string response;
  struct curl_slist* headers = nullptr;
  headers = curl_slist_append(headers, "Content-Type: application/json");
  headers = curl_slist_append(headers, "Accept: application/json");
  std::string auth;
  if (!options_.api_key.empty()) {
    auth = "Authorization: Bearer " + options_.api_key;
    headers = curl_slist_append(headers, auth.c_str());
  }
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_POST, 1L);
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, payload.data());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE, static_cast<long>(payload.size()));
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, &AppendBody);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &response);
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);  // timeouts without SIGALRM (threads).
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS,
                   static_cast<long>(std::max<int64_t>(1, absl::ToInt64Milliseconds(timeout))));
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS,
                   static_cast<long>(std::max<int64_t>(
                       1, absl::ToInt64Milliseconds(std::min(timeout, options_.connect_timeout)))));
  const CURLcode code = curl_easy_perform(curl);
  long http_status = 0;
  curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &http_status);
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  if (code == CURLE_OPERATION_TIMEDOUT) {
    return absl::DeadlineExceededError(
        absl::StrCat("llm: timed out after ", absl::FormatDuration(timeout)));
  }
  if (code != CURLE_OK) {
    return absl::UnavailableError(absl::StrCat("llm: ", curl_easy_strerror(code)));
  }
  if (http_status < 200 || http_status >= 300) {
    return absl::UnavailableError(absl::StrCat("llm: HTTP ", http_status, ": ", Snippet(response)));
  }
  return ContentOf(response);
}

}  // namespace negrasp::parser
