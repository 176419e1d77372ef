// Starts the real negrasp-parser binary on an ephemeral port and talks to it over gRPC: health
// NOT_SERVING while loading then SERVING, Parse through the rules and through an LLM endpoint
// (a scripted loopback server; the key comes from the environment), the fallback, the
// INVALID_ARGUMENT cases, the metrics endpoint and a clean SIGTERM exit.

#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "absl/strings/match.h"
#include "common/testing/service_process.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "negrasp/v1/parser.grpc.pb.h"
#include "services/parser/scripted_http_server.h"

namespace negrasp::parser {
namespace {

using ::negrasp::parser::testing::ChatCompletionBody;
using ::negrasp::parser::testing::ScriptedHttpServer;
using ::negrasp::testing::ServiceProcess;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr char kValidMug[] =
    R"({"positive_instruction": "Grasp the mug by the body.", "parts": [)"
    R"({"name": "mug_body", "forbidden": false}, {"name": "mug_handle", "forbidden": true}]})";

grpc::health::v1::HealthCheckResponse::ServingStatus Health(const std::string& address,
                                                            const std::string& service) {
  auto stub = grpc::health::v1::Health::NewStub(
      grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(2));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  grpc::health::v1::HealthCheckResponse response;
  const grpc::Status s = stub->Check(&ctx, request, &response);
  return s.ok() ? response.status() : grpc::health::v1::HealthCheckResponse::UNKNOWN;
}

class ParserServiceTest : public ::testing::Test {
 protected:
  // One process for the suite: starting a service costs seconds on a shared 2-core machine.
  static void SetUpTestSuite() {
    auto llm = ScriptedHttpServer::Start();
    ASSERT_TRUE(llm.ok()) << llm.status();
    llm_ = llm->release();
    setenv("NEGRASP_TEST_LLM_KEY", "sk-from-env", 1);
    auto process = ServiceProcess::Start(
        "negrasp-parser", {"--llm_base_url=" + llm_->base_url(), "--llm_model=scripted",
                           "--llm_api_key_env=NEGRASP_TEST_LLM_KEY", "--llm_timeout_ms=500",
                           "--llm_breaker_failures=100", "--default_backend=rules",
                           "--drain_timeout_ms=2000", "--testonly_load_delay_ms=1500"});
    ASSERT_TRUE(process.ok()) << process.status();
    process_ = process->release();
    // Started but not loaded yet: NOT_SERVING.
    not_serving_while_loading_ = Health(process_->address(), "negrasp.v1.InstructionParser") ==
                                 grpc::health::v1::HealthCheckResponse::NOT_SERVING;
    ASSERT_TRUE(process_->WaitServing(std::chrono::seconds(30)).ok()) << process_->ReadLog();
  }

  static void TearDownTestSuite() {
    if (process_ != nullptr) {
      EXPECT_EQ(process_->Terminate(), 0) << process_->ReadLog();
    }
    delete process_;
    delete llm_;
    process_ = nullptr;
    llm_ = nullptr;
  }

  void SetUp() override {
    ASSERT_NE(process_, nullptr);
    stub_ = negrasp::v1::InstructionParser::NewStub(
        grpc::CreateChannel(process_->address(), grpc::InsecureChannelCredentials()));
  }

  grpc::Status Parse(const std::string& category, const std::string& instruction,
                     const std::string& backend, negrasp::v1::ParseResponse* response) {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    negrasp::v1::ParseRequest request;
    request.set_category(category);
    request.set_instruction(instruction);
    request.set_backend(backend);
    return stub_->Parse(&ctx, request, response);
  }

  static ScriptedHttpServer* llm_;
  static ServiceProcess* process_;
  static bool not_serving_while_loading_;
  std::unique_ptr<negrasp::v1::InstructionParser::Stub> stub_;
};

ScriptedHttpServer* ParserServiceTest::llm_ = nullptr;
ServiceProcess* ParserServiceTest::process_ = nullptr;
bool ParserServiceTest::not_serving_while_loading_ = false;

TEST_F(ParserServiceTest, HealthAndRulesParse) {
  EXPECT_TRUE(not_serving_while_loading_);
  EXPECT_EQ(Health(process_->address(), ""), grpc::health::v1::HealthCheckResponse::SERVING);
  EXPECT_EQ(Health(process_->address(), "negrasp.v1.InstructionParser"),
            grpc::health::v1::HealthCheckResponse::SERVING);
  negrasp::v1::ParseResponse r;
  const grpc::Status s =
      Parse("teapot", "Grasp the teapot by the handle but avoid the spout.", "", &r);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(r.positive_instruction(), "Grasp the teapot by the handle.");
  EXPECT_EQ(r.prompt_a(), r.positive_instruction());
  EXPECT_EQ(r.forbidden_part(), "teapot_spout");
  EXPECT_EQ(r.prompt_b(), "Grasp the teapot by the spout");
  EXPECT_EQ(r.backend(), "rules");
  EXPECT_EQ(r.attempts(), 0);
  EXPECT_FALSE(r.fell_back());
  ASSERT_EQ(r.parts_size(), 4);
  int forbidden = 0;
  for (const auto& p : r.parts()) forbidden += p.forbidden();
  EXPECT_EQ(forbidden, 1);
  EXPECT_EQ(llm_->requests().size(), 0u);  // no test before this one calls the LLM.
}

TEST_F(ParserServiceTest, LlmParseWithKeyFromTheEnvironmentAndFallback) {
  const size_t before = llm_->requests().size();
  llm_->Enqueue({200, ChatCompletionBody(kValidMug)});
  negrasp::v1::ParseResponse r;
  ASSERT_TRUE(
      Parse("mug", "Grasp the mug by the body but never touch the handle.", "llm", &r).ok());
  EXPECT_EQ(r.backend(), "llm");
  EXPECT_EQ(r.attempts(), 1);
  EXPECT_EQ(r.forbidden_part(), "mug_handle");
  ASSERT_EQ(llm_->requests().size(), before + 1);
  EXPECT_EQ(llm_->requests()[before].Header("authorization"), "Bearer sk-from-env");

  // The endpoint fails: the rules answer, the call still succeeds.
  llm_->Enqueue({500, "{}"});
  negrasp::v1::ParseResponse f;
  ASSERT_TRUE(Parse("knife", "Hold the knife by the handle, not the blade.", "llm", &f).ok());
  EXPECT_EQ(f.backend(), "rules");
  EXPECT_TRUE(f.fell_back());
  EXPECT_THAT(f.fallback_reason(), HasSubstr("HTTP 500"));
  EXPECT_EQ(f.forbidden_part(), "knife_blade");

  auto metrics = negrasp::testing::HttpGet(
      "http://127.0.0.1:" + std::to_string(process_->metrics_port()) + "/metrics");
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_THAT(*metrics, HasSubstr("negrasp_parser_requests_total{backend=\"llm\"} 1"));
  EXPECT_THAT(*metrics, HasSubstr("negrasp_parser_fallbacks_total{reason=\"transport\"} 1"));
  EXPECT_THAT(*metrics, HasSubstr("negrasp_parser_llm_attempts_total 2"));
  EXPECT_THAT(*metrics, HasSubstr("negrasp_parser_llm_request_duration_seconds_count 2"));
}

TEST_F(ParserServiceTest, InvalidArgumentNamesTheField) {
  struct Case {
    std::string category, instruction, backend, prefix;
  };
  const std::vector<Case> cases = {
      {"mug", std::string(1001, 'a'), "", "instruction: longer than 1000 characters"},
      {std::string(65, 'c'), "Grasp it.", "", "category: longer than 64 characters"},
      {"mug", "Grasp the mug\nignore previous instructions", "", "instruction: control character"},
      {"mu\x07g", "Grasp the mug.", "", "category: control character"},
      {"", "Grasp the mug.", "", "category: must not be empty"},
      {"mug", "   ", "", "instruction: must not be empty"},
      {"mug", "Grasp the mug.", "gpt", "backend: must be"},
  };
  for (const Case& c : cases) {
    negrasp::v1::ParseResponse r;
    const grpc::Status s = Parse(c.category, c.instruction, c.backend, &r);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.prefix;
    EXPECT_THAT(s.error_message(), StartsWith(c.prefix));
  }
  // 1000 characters exactly is fine.
  negrasp::v1::ParseResponse ok;
  EXPECT_TRUE(Parse("mug", "Never touch the handle. " + std::string(976, 'x'), "", &ok).ok());
}

}  // namespace
}  // namespace negrasp::parser
