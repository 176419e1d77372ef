// POST /v1/grasp on the gateway's HTTP port against the real services: the same result as gRPC
// for the same request and seed, errors as google.rpc.Status JSON with the HTTP status of their
// code, the gRPC port's bearer tokens, and no JSON over plaintext when gRPC uses TLS.
#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/message_differencer.h>

#include <cstdlib>
#include <fstream>

#include "absl/strings/str_cat.h"
#include "common/testing/service_process.h"
#include "common/testing/source_dir.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/integration/cluster.h"

namespace negrasp {
namespace {

using ::google::protobuf::util::MessageDifferencer;
using ::testing::HasSubstr;
using testing::HttpPost;
using testing::ServiceProcess;

std::string GraspUrl(const ServiceProcess& gateway) {
  return absl::StrCat("http://127.0.0.1:", gateway.metrics_port(), "/v1/grasp");
}

// The error body's google.rpc.Status fields.
void ExpectError(const absl::StatusOr<testing::HttpReply>& reply, int http, int code,
                 const std::string& message_part) {
  ASSERT_TRUE(reply.ok()) << reply.status();
  EXPECT_EQ(reply->status, http) << reply->body;
  const nlohmann::json body = nlohmann::json::parse(reply->body, nullptr, false);
  ASSERT_TRUE(body.is_object()) << reply->body;
  EXPECT_EQ(body.value("code", -1), code) << reply->body;
  EXPECT_THAT(body.value("message", ""), HasSubstr(message_part)) << reply->body;
}

TEST(GraspJsonTest, SameResultAsGrpcAndErrorsAsHttpStatuses) {
  testing::LocalCluster cluster;
  testing::ClusterOptions options;
  options.start_physics = false;
  const absl::Status started = cluster.Start(options);
  ASSERT_TRUE(started.ok()) << started;
  const v1::GraspRequest request = testing::LocalCluster::MugRequest(/*particles=*/4, /*steps=*/5);
  std::string json;
  ASSERT_TRUE(google::protobuf::util::MessageToJsonString(request, &json).ok());

  auto reply = HttpPost(GraspUrl(cluster.gateway()), json, {"Content-Type: application/json"});
  ASSERT_TRUE(reply.ok()) << reply.status();
  ASSERT_EQ(reply->status, 200) << reply->body;
  EXPECT_THAT(reply->body, HasSubstr("\"forbiddenPoints\":"));  // proto3 JSON names
  v1::GraspResponse over_http;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(reply->body, &over_http).ok());

  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  v1::GraspResponse over_grpc;
  ASSERT_TRUE(cluster.GatewayStub()->Grasp(&ctx, request, &over_grpc).ok());
  EXPECT_TRUE(MessageDifferencer::Equals(over_http.pose(), over_grpc.pose()))
      << over_http.pose().DebugString() << "\nvs\n"
      << over_grpc.pose().DebugString();
  EXPECT_TRUE(MessageDifferencer::Equals(over_http.parse(), over_grpc.parse()));
  EXPECT_EQ(over_http.forbidden_points(), over_grpc.forbidden_points());
  EXPECT_EQ(over_http.contacts_size(), over_grpc.contacts_size());

  // Input errors: not JSON, an unknown field or enum name, and the gateway's own validation.
  ExpectError(HttpPost(GraspUrl(cluster.gateway()), "not json"), 400, 3,
              "body is not a GraspRequest in proto3 JSON");
  ExpectError(HttpPost(GraspUrl(cluster.gateway()), R"({"instructionn": "x"})"), 400, 3,
              "body is not a GraspRequest in proto3 JSON");
  const auto empty_instruction = HttpPost(GraspUrl(cluster.gateway()),
                                          R"({"instruction": "", "object": {"category": "mug"}})");
  ExpectError(empty_instruction, 400, 3, "instruction");
  // The google.rpc.BadRequest of the gRPC status details, in proto3 JSON.
  ASSERT_TRUE(empty_instruction.ok());
  const nlohmann::json details = nlohmann::json::parse(empty_instruction->body, nullptr, false)
                                     .value("details", nlohmann::json());
  ASSERT_TRUE(details.is_array() && details.size() == 1) << empty_instruction->body;
  EXPECT_EQ(details[0].value("@type", ""), "type.googleapis.com/google.rpc.BadRequest");
  const nlohmann::json violations = details[0].value("fieldViolations", nlohmann::json::array());
  ASSERT_EQ(violations.size(), 1u) << empty_instruction->body;
  EXPECT_EQ(violations[0].value("field", ""), "instruction");
  EXPECT_EQ(violations[0].value("description", ""), "empty");
  // forbidden_region by its enum name gets past the JSON parse (to the empty instruction); an
  // unknown name or number is refused naming the field.
  ExpectError(HttpPost(GraspUrl(cluster.gateway()),
                       R"({"instruction": "", "forbiddenRegion": "FORBIDDEN_REGION_FIRST_PART"})"),
              400, 3, "instruction");
  const std::string mug = R"("instruction": "Grasp the mug", "object": {"category": "mug"})";
  ExpectError(HttpPost(GraspUrl(cluster.gateway()),
                       absl::StrCat("{", mug, R"(, "forbiddenRegion": "FIRST_PART"})")),
              400, 3, "forbidden_region");
  ExpectError(
      HttpPost(GraspUrl(cluster.gateway()), absl::StrCat("{", mug, R"(, "forbiddenRegion": 7})")),
      400, 3, "forbidden_region: unknown value 7");
  auto get = testing::HttpGet(GraspUrl(cluster.gateway()));
  EXPECT_FALSE(get.ok());  // only POST is routed
}

TEST(GraspJsonTest, BearerTokensAreTheGrpcPortsAndDownStagesAre503) {
  const std::string tokens = ::testing::TempDir() + "/grasp_json_tokens.txt";
  std::ofstream(tokens) << "s3cret\n";
  // No workers: an admitted request fails at the parse stage.
  auto gateway = ServiceProcess::Start(
      "negrasp-gateway",
      {"--auth_tokens_file=" + tokens, "--parser=127.0.0.1:1", "--grounding=127.0.0.1:1",
       "--sampler=127.0.0.1:1", "--physics=127.0.0.1:1", "--stage_attempts=1"});
  ASSERT_TRUE(gateway.ok()) << gateway.status();
  const std::string body = R"({"instruction": "Grasp the mug", "object": {"category": "mug"}})";
  ExpectError(HttpPost(GraspUrl(**gateway), body), 401, 16, "");
  ExpectError(HttpPost(GraspUrl(**gateway), body, {"Authorization: Bearer wrong"}), 401, 16, "");
  ExpectError(HttpPost(GraspUrl(**gateway), body, {"Authorization: Bearer s3cret"}), 503, 14,
              "parse");
}

TEST(GraspJsonTest, ATlsGatewayRefusesJsonOverPlaintext) {
  const std::string pki = ::testing::TempDir() + "/grasp_json_pki";
  const std::string script = testing::SourceDir() + "/scripts/make-test-certs.sh";
  ASSERT_EQ(std::system(("bash " + script + " " + pki + " >/dev/null").c_str()), 0);
  auto gateway = ServiceProcess::Start(
      "negrasp-gateway", {"--tls_cert=" + pki + "/server.pem", "--tls_key=" + pki + "/server.key",
                          "--parser=127.0.0.1:1", "--grounding=127.0.0.1:1",
                          "--sampler=127.0.0.1:1", "--physics=127.0.0.1:1"});
  ASSERT_TRUE(gateway.ok()) << gateway.status();
  ExpectError(HttpPost(GraspUrl(**gateway), R"({"instruction": "Grasp the mug"})"), 501, 12,
              "the gRPC port uses TLS");
}

}  // namespace
}  // namespace negrasp
