// negrasp-bench against a real local stack (LocalCluster's workers behind a gateway that serves
// TLS and requires a bearer token): the --json file holds the run's metadata, each level's
// accounting and latencies, the per-stage breakdown from the responses' stage reports, and in
// stream mode the requests in flight stay under --stream_in_flight per stream. Without the token
// every request is refused.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/testing/service_process.h"
#include "common/testing/source_dir.h"
#include "nlohmann/json.hpp"
#include "tests/integration/cluster.h"

namespace negrasp {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class BenchJsonTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pki_ = ::testing::TempDir() + "/bench_json_pki";
    const std::string script = testing::SourceDir() + "/scripts/make-test-certs.sh";
    ASSERT_EQ(std::system(("bash " + script + " " + pki_ + " >/dev/null").c_str()), 0);
    cluster_ = new testing::LocalCluster;
    testing::ClusterOptions options;
    options.start_physics = false;
    ASSERT_TRUE(cluster_->Start(options).ok());
    // A second gateway over the same workers, with TLS and tokens. The harness's readiness
    // poll speaks plaintext, so negrasp-cli waits for it over TLS.
    auto gateway = testing::ServiceProcess::Start(
        "negrasp-gateway",
        {"--tls_cert=" + pki_ + "/server.pem", "--tls_key=" + pki_ + "/server.key",
         "--auth_tokens_file=" + pki_ + "/tokens.txt", "--parser=" + cluster_->parser().address(),
         "--grounding=" + cluster_->grounding().address(),
         "--sampler=" + cluster_->sampler().address(), "--physics=127.0.0.1:1"});
    ASSERT_TRUE(gateway.ok()) << gateway.status();
    tls_gateway_ = gateway->release();
    ASSERT_EQ(std::system(absl::StrCat(testing::BinaryPath("negrasp-cli"),
                                       " wait --target=", tls_gateway_->address(), " --ca=", pki_,
                                       "/ca.pem --timeout_s=60 >/dev/null")
                              .c_str()),
              0);
  }
  static void TearDownTestSuite() {
    delete tls_gateway_;
    tls_gateway_ = nullptr;
    delete cluster_;
    cluster_ = nullptr;
  }

  // Runs the bench with the stack's address, TLS CA and small steering; returns its --json.
  nlohmann::json Bench(const std::string& name, const std::vector<std::string>& args,
                       int expected_exit = 0) {
    const std::string json = ::testing::TempDir() + "/" + name + ".json";
    const std::string log = ::testing::TempDir() + "/" + name + ".log";
    std::string command = absl::StrCat(
        testing::BinaryPath("negrasp-bench"), " --target=", tls_gateway_->address(), " --ca=", pki_,
        "/ca.pem --particles=4 --steps=5 --json=", json, " --git_revision=test-rev");
    for (const std::string& a : args) absl::StrAppend(&command, " ", a);
    absl::StrAppend(&command, " > ", log, " 2>&1");
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == expected_exit) << Slurp(log);
    return nlohmann::json::parse(Slurp(json), nullptr, /*allow_exceptions=*/false);
  }

  static std::string pki_;
  static testing::LocalCluster* cluster_;
  static testing::ServiceProcess* tls_gateway_;
};

std::string BenchJsonTest::pki_;
testing::LocalCluster* BenchJsonTest::cluster_ = nullptr;
testing::ServiceProcess* BenchJsonTest::tls_gateway_ = nullptr;

TEST_F(BenchJsonTest, StreamModeReportsStagesMetadataAndKeepsInFlightUnderTheCap) {
  const nlohmann::json run =
      Bench("stream", {"--token_file=" + pki_ + "/tokens.txt", "--mode=stream", "--concurrency=2",
                       "--stream_in_flight=1", "--count=6"});
  ASSERT_TRUE(run.is_object()) << run;
  EXPECT_EQ(run["meta"]["git_revision"], "test-rev");
  EXPECT_EQ(run["meta"]["flags"]["mode"], "stream");
  EXPECT_EQ(run["meta"]["flags"]["stream_in_flight"], "1");
  EXPECT_GT(run["meta"]["machine"]["cores"].get<int>(), 0);
  EXPECT_FALSE(run["meta"]["machine"]["cpu_model"].get<std::string>().empty());
  EXPECT_TRUE(run["complete"].get<bool>());
  ASSERT_EQ(run["levels"].size(), 1u);
  const nlohmann::json& level = run["levels"][0];
  EXPECT_EQ(level["streams"], 2);
  EXPECT_EQ(level["sent"], 6);
  EXPECT_EQ(level["codes"]["OK"], 6) << level;
  EXPECT_EQ(level["ok"], 6);
  // Two streams, one request outstanding on each.
  EXPECT_GE(level["peak_in_flight"].get<int>(), 1);
  EXPECT_LE(level["peak_in_flight"].get<int>(), 2);
  const double p50 = level["latency_s"]["p50"].get<double>();
  EXPECT_GT(p50, 0);
  for (const char* stage : {"parse", "ground", "sample"}) {
    SCOPED_TRACE(stage);
    ASSERT_TRUE(level["stages"].contains(stage)) << level["stages"];
    const nlohmann::json& st = level["stages"][stage];
    EXPECT_EQ(st["count"], 6);
    EXPECT_GT(st["p50_s"].get<double>(), 0);
    EXPECT_LE(st["p50_s"].get<double>(), st["p99_s"].get<double>());
    EXPECT_LE(st["p99_s"].get<double>(), st["max_s"].get<double>());
    EXPECT_LE(st["p50_s"].get<double>(), level["latency_s"]["max"].get<double>());
  }
  EXPECT_FALSE(level["stages"].contains("validate"));  // not asked for
}

TEST_F(BenchJsonTest, UnaryLevelsAndARefusalWithoutTheToken) {
  const nlohmann::json run =
      Bench("unary", {"--token_file=" + pki_ + "/tokens.txt", "--concurrency=1,2", "--count=4"});
  ASSERT_TRUE(run.is_object()) << run;
  ASSERT_EQ(run["levels"].size(), 2u);
  EXPECT_EQ(run["levels"][1]["concurrency"], 2);
  EXPECT_EQ(run["levels"][1]["codes"]["OK"], 4);
  EXPECT_LE(run["levels"][0]["peak_in_flight"].get<int>(), 1);
  EXPECT_EQ(run["levels"][0]["stages"]["sample"]["count"], 4);
  // No token: every request answered UNAUTHENTICATED, and accounted for.
  const nlohmann::json refused = Bench("refused", {"--count=2"});
  ASSERT_TRUE(refused.is_object());
  EXPECT_EQ(refused["levels"][0]["codes"]["UNAUTHENTICATED"], 2) << refused;
  EXPECT_TRUE(refused["levels"][0]["stages"].empty());
}

}  // namespace
}  // namespace negrasp
