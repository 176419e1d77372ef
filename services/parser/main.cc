// negrasp-parser: the instruction parser service (paper Sec. 3.2). Splits an instruction into
// the positive rewrite (prompt A), the part vocabulary with forbidden flags and prompt B.
//
//   negrasp-parser --listen=0.0.0.0:7101 --metrics_listen=0.0.0.0:9101              # rules only
//   NEGRASP_LLM_API_KEY=sk-... negrasp-parser --llm_base_url=https://api.openai.com/v1
//       --llm_model=gpt-4o-mini                                              # LLM, rules fallback
//   negrasp-parser --llm_flavor=ollama --llm_base_url=http://127.0.0.1:11434 --llm_model=gemma3
//
// The API key is read from the environment variable named by --llm_api_key_env or from
// --llm_api_key_file, never from a flag value. Health is NOT_SERVING until the parser is loaded.

#include <grpcpp/grpcpp.h>

#include <iostream>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"
#include "common/rpc/server.h"
#include "services/parser/instruction_parser.h"
#include "services/parser/parser_service.h"

ABSL_FLAG(std::string, default_backend, "",
          "Backend when a request names none: rules or llm (default: llm when --llm_base_url is "
          "set, else rules)");
ABSL_FLAG(std::string, llm_base_url, "",
          "OpenAI-compatible base URL, e.g. http://127.0.0.1:8080/v1 (ollama: "
          "http://127.0.0.1:11434); empty = no LLM");
ABSL_FLAG(std::string, llm_model, "", "Model name sent in each request");
ABSL_FLAG(std::string, llm_flavor, "openai", "Server dialect: openai, vllm, llamacpp or ollama");
ABSL_FLAG(std::string, llm_api_key_env, "NEGRASP_LLM_API_KEY",
          "Name of the environment variable holding the API key");
ABSL_FLAG(std::string, llm_api_key_file, "",
          "File holding the API key (wins over the environment variable)");
ABSL_FLAG(int, llm_timeout_ms, 20000, "Timeout of one chat-completion request, milliseconds");
ABSL_FLAG(int, llm_connect_timeout_ms, 2000, "Connect timeout, milliseconds");
ABSL_FLAG(int, llm_max_attempts, 3, "Attempts per parse when replies fail validation");
ABSL_FLAG(double, llm_temperature, 0.6, "Temperature of the first attempt; the last uses 0");
ABSL_FLAG(bool, llm_few_shot, true, "Send the paper's teapot example as a few-shot turn");
ABSL_FLAG(int, llm_max_tokens, 1024, "max_tokens of each request");
ABSL_FLAG(int, llm_breaker_failures, 3, "Consecutive LLM failures that open the breaker");
ABSL_FLAG(int, llm_breaker_cooldown_ms, 30000, "Open-breaker cool-down before a probe, ms");
ABSL_FLAG(int, llm_cache_size, 1024, "LLM parse cache entries (0 disables)");
ABSL_FLAG(int, testonly_load_delay_ms, 0, "Test hook: wait this long before loading");

namespace {

absl::StatusOr<negrasp::parser::ParserOptions> OptionsFromFlags() {
  negrasp::parser::ParserOptions options;
  const std::string base_url = absl::GetFlag(FLAGS_llm_base_url);
  if (!base_url.empty()) {
    negrasp::parser::LlmParserOptions llm;
    llm.client.base_url = base_url;
    llm.client.model = absl::GetFlag(FLAGS_llm_model);
    auto flavor = negrasp::parser::ParseLlmFlavor(absl::GetFlag(FLAGS_llm_flavor));
    if (!flavor.ok()) return flavor.status();
    llm.client.flavor = *flavor;
    auto key = negrasp::parser::LoadApiKey(absl::GetFlag(FLAGS_llm_api_key_env),
                                           absl::GetFlag(FLAGS_llm_api_key_file));
    if (!key.ok()) return key.status();
    llm.client.api_key = *key;
    llm.client.timeout = absl::Milliseconds(absl::GetFlag(FLAGS_llm_timeout_ms));
    llm.client.connect_timeout = absl::Milliseconds(absl::GetFlag(FLAGS_llm_connect_timeout_ms));
    llm.client.max_tokens = absl::GetFlag(FLAGS_llm_max_tokens);
    llm.max_attempts = absl::GetFlag(FLAGS_llm_max_attempts);
    llm.initial_temperature = absl::GetFlag(FLAGS_llm_temperature);
    llm.few_shot = absl::GetFlag(FLAGS_llm_few_shot);
    llm.breaker_failure_threshold = absl::GetFlag(FLAGS_llm_breaker_failures);
    llm.breaker_cool_down = absl::Milliseconds(absl::GetFlag(FLAGS_llm_breaker_cooldown_ms));
    llm.cache_capacity = static_cast<size_t>(std::max(0, absl::GetFlag(FLAGS_llm_cache_size)));
    options.llm = llm;
  }
  const std::string backend = absl::GetFlag(FLAGS_default_backend);
  options.default_backend = !backend.empty() ? backend : (options.llm ? "llm" : "rules");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  auto options = OptionsFromFlags();
  if (!options.ok()) {
    std::cerr << "negrasp-parser: " << options.status() << std::endl;
    return 2;
  }
  negrasp::rpc::ServiceHost host(negrasp::rpc::ServerOptionsFromFlags("parser"));
  negrasp::parser::ParserService service(&host);
  host.AddService(&service, "negrasp.v1.InstructionParser");
  if (absl::Status s = host.Start(); !s.ok()) {
    std::cerr << "negrasp-parser: " << s << std::endl;
    return 1;
  }
  // Health stays NOT_SERVING while the lexicons and the LLM client are built.
  if (const int delay = absl::GetFlag(FLAGS_testonly_load_delay_ms); delay > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
  }
  auto parser = negrasp::parser::InstructionParser::Create(*options, &host.metrics());
  if (!parser.ok()) {
    std::cerr << "negrasp-parser: " << parser.status() << std::endl;
    host.RequestShutdown();
    host.WaitForShutdown();
    return 2;
  }
  service.SetParser(parser->get());
  host.SetServing(true);
  std::cerr << "{\"service\":\"parser\",\"event\":\"loaded\",\"default_backend\":\""
            << options->default_backend << "\",\"llm\":" << (options->llm ? "true" : "false") << "}"
            << std::endl;
  return host.WaitForShutdown();
}
