// TLS, mutual TLS between the gateway and its workers, and bearer-token authentication, over the
// real binaries with a throwaway PKI from scripts/make-test-certs.sh.
#include <grpcpp/grpcpp.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/rpc/client.h"
#include "common/testing/service_process.h"
#include "common/testing/source_dir.h"
#include "gmock/gmock.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "gtest/gtest.h"
#include "negrasp/v1/gateway.grpc.pb.h"

namespace negrasp {
namespace {

using testing::ServiceProcess;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class SecurityTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pki_ = ::testing::TempDir() + "/negrasp-pki";
    const std::string script = testing::SourceDir() + "/scripts/make-test-certs.sh";
    ASSERT_EQ(std::system(("bash " + script + " " + pki_ + " >/dev/null").c_str()), 0);
  }
  static std::string P(const std::string& name) { return pki_ + "/" + name; }

  // Health check over TLS with the given client identity; returns the call status.
  static grpc::Status HealthOverTls(int port, const std::string& cert, const std::string& key) {
    rpc::ChannelOptions options;
    options.ca_file = P("ca.pem");
    options.cert_file = cert;
    options.key_file = key;
    options.server_name_override = "localhost";
    options.max_attempts = 1;
    absl::StatusOr<std::shared_ptr<grpc::Channel>> channel =
        rpc::MakeChannel("127.0.0.1:" + std::to_string(port), options);
    if (!channel.ok()) {
      return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT,
                          std::string(channel.status().message()));
    }
    auto stub = grpc::health::v1::Health::NewStub(*channel);
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    grpc::health::v1::HealthCheckRequest request;
    grpc::health::v1::HealthCheckResponse response;
    return stub->Check(&ctx, request, &response);
  }

  static std::string pki_;
};
std::string SecurityTest::pki_;

TEST_F(SecurityTest, WorkerWithMutualTlsAdmitsOnlyTheGatewayCertificate) {
  auto worker = ServiceProcess::Start(
      "negrasp-grounding", {"--tls_cert=" + P("server.pem"), "--tls_key=" + P("server.key"),
                            "--tls_client_ca=" + P("client-ca.pem")});
  ASSERT_TRUE(worker.ok()) << worker.status();
  const int port = (*worker)->grpc_port();
  EXPECT_TRUE(HealthOverTls(port, P("gateway-client.pem"), P("gateway-client.key")).ok());
  EXPECT_FALSE(HealthOverTls(port, "", "").ok()) << "no client certificate must be refused";
  EXPECT_FALSE(HealthOverTls(port, P("rogue-client.pem"), P("rogue-client.key")).ok())
      << "a certificate from another CA must be refused";
  // Plaintext is refused too.
  auto plain = grpc::health::v1::Health::NewStub(
      grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()));
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(3));
  grpc::health::v1::HealthCheckResponse response;
  EXPECT_FALSE(plain->Check(&ctx, {}, &response).ok());
  EXPECT_EQ((*worker)->Terminate(), 0);
}

TEST_F(SecurityTest, GatewayRequiresBearerTokenOverTls) {
  auto gateway = ServiceProcess::Start(
      "negrasp-gateway",
      {"--tls_cert=" + P("server.pem"), "--tls_key=" + P("server.key"),
       "--auth_tokens_file=" + P("tokens.txt"), "--parser=127.0.0.1:1", "--grounding=127.0.0.1:1",
       "--sampler=127.0.0.1:1", "--physics=127.0.0.1:1", "--stage_attempts=1"});
  ASSERT_TRUE(gateway.ok()) << gateway.status();
  rpc::ChannelOptions options;
  options.ca_file = P("ca.pem");
  options.server_name_override = "localhost";
  absl::StatusOr<std::shared_ptr<grpc::Channel>> channel =
      rpc::MakeChannel((*gateway)->address(), options);
  ASSERT_TRUE(channel.ok()) << channel.status();
  auto stub = v1::GraspGateway::NewStub(*channel);
  std::string token = ReadFile(P("tokens.txt"));
  token.erase(token.find_last_not_of("\n") + 1);

  auto call = [&](const std::string& header) {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    if (!header.empty()) ctx.AddMetadata("authorization", header);
    v1::GraspRequest request;
    request.set_instruction("Grasp the mug by the body");
    request.mutable_object()->set_category("mug");
    for (int i = 0; i < 9; ++i) request.mutable_object()->mutable_points()->add_xyz(0.01f * i);
    v1::GraspResponse response;
    return stub->Grasp(&ctx, request, &response);
  };
  EXPECT_EQ(call("").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(call("Bearer wrong-token").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  // With the right token the call is admitted and fails later, at the (absent) parser.
  grpc::Status admitted = call("Bearer " + token);
  EXPECT_EQ(admitted.error_code(), grpc::StatusCode::UNAVAILABLE) << admitted.error_message();
  EXPECT_THAT(admitted.error_message(), ::testing::HasSubstr("parse"));
  // The token never shows up in the gateway's log.
  EXPECT_EQ((*gateway)->ReadLog().find(token), std::string::npos);
  EXPECT_EQ((*gateway)->Terminate(), 0);
}

}  // namespace
}  // namespace negrasp
