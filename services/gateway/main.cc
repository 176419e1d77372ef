// negrasp-gateway: the entry point robot software calls (see gateway_service.h).
#include <grpcpp/grpcpp.h>

#include <iostream>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "common/rpc/client.h"
#include "common/rpc/server.h"
#include "services/gateway/gateway_service.h"
#include "services/gateway/grasp_json.h"
#include "services/gateway/viewer/viewer_http.h"

ABSL_FLAG(std::string, parser, "127.0.0.1:7101",
          "Parser replicas: host:port[,host:port...] or a dns: target");
ABSL_FLAG(std::string, grounding, "127.0.0.1:7201", "Grounding replicas");
ABSL_FLAG(std::string, sampler, "127.0.0.1:7301", "Sampler replicas");
ABSL_FLAG(std::string, physics, "127.0.0.1:7401", "Physics replicas");
ABSL_FLAG(int, stage_attempts, 3, "Attempts per stage on UNAVAILABLE (1 = no retry)");
ABSL_FLAG(int, stream_concurrency, 8, "Concurrent requests per GraspStream");
ABSL_FLAG(std::string, upstream_ca, "", "PEM CA that signed the workers' certificates (TLS)");
ABSL_FLAG(std::string, upstream_cert, "", "PEM client certificate for mTLS to the workers");
ABSL_FLAG(std::string, upstream_key, "", "PEM client key for mTLS to the workers");
ABSL_FLAG(std::string, auth_tokens_file, "",
          "File of accepted bearer tokens / API keys, one per line (empty = no authentication)");
ABSL_FLAG(std::string, upstream_server_name, "",
          "Expected name in the workers' certificates (default: from the target)");
ABSL_FLAG(double, http_timeout_s, 300, "Deadline of a POST /v1/grasp call on the HTTP port");
ABSL_FLAG(double, min_forbidden_confidence, negrasp::gateway::kDefaultMinForbiddenConfidence,
          "A forbidden part whose points all have a grounding confidence below this (0..1) is "
          "dropped like a part with no point: FAILED_PRECONDITION unless the request sets "
          "accept_unresolved_negation (0 = never)");

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "negrasp-gateway --listen=HOST:PORT --parser=... --grounding=... --sampler=... "
      "--physics=...");
  absl::ParseCommandLine(argc, argv);
  using namespace negrasp;

  rpc::ChannelOptions channel_options;
  channel_options.max_attempts = 1;  // The gateway's own stage loop retries on another replica.
  channel_options.ca_file = absl::GetFlag(FLAGS_upstream_ca);
  channel_options.cert_file = absl::GetFlag(FLAGS_upstream_cert);
  channel_options.key_file = absl::GetFlag(FLAGS_upstream_key);
  channel_options.server_name_override = absl::GetFlag(FLAGS_upstream_server_name);

  gateway::GatewayOptions options;
  options.parser_target = absl::GetFlag(FLAGS_parser);
  options.grounding_target = absl::GetFlag(FLAGS_grounding);
  options.sampler_target = absl::GetFlag(FLAGS_sampler);
  options.physics_target = absl::GetFlag(FLAGS_physics);
  options.max_stage_attempts = std::max(1, absl::GetFlag(FLAGS_stage_attempts));
  options.stream_concurrency = absl::GetFlag(FLAGS_stream_concurrency);
  options.min_forbidden_confidence = absl::GetFlag(FLAGS_min_forbidden_confidence);
  if (!(options.min_forbidden_confidence >= 0 && options.min_forbidden_confidence <= 1)) {
    std::cerr << "negrasp-gateway: --min_forbidden_confidence: " << options.min_forbidden_confidence
              << " is outside [0, 1]" << std::endl;
    return 2;
  }

  if (const std::string tokens = absl::GetFlag(FLAGS_auth_tokens_file); !tokens.empty()) {
    auto auth = rpc::TokenAuthenticator::FromFile(tokens);
    if (!auth.ok()) {
      std::cerr << "negrasp-gateway: " << auth.status() << std::endl;
      return 1;
    }
    options.auth = std::move(*auth);
  }

  const rpc::ServerOptions server_options = rpc::ServerOptionsFromFlags("gateway");
  rpc::ServiceHost host(server_options);
  host.AddHttpHandler("POST", "/v1/grasp",
                      gateway::MakeGraspJsonHandler(gateway::SelfChannel(server_options, &host),
                                                    absl::GetFlag(FLAGS_http_timeout_s)));
  gateway::AddViewerRoutes(&host);  // GET /viewer, POST /v1/scene
  // One channel per stage, in the order parser, grounding, sampler, physics.
  std::vector<std::shared_ptr<grpc::Channel>> channels;
  for (const std::string* target : {&options.parser_target, &options.grounding_target,
                                    &options.sampler_target, &options.physics_target}) {
    absl::StatusOr<std::shared_ptr<grpc::Channel>> channel =
        rpc::MakeChannel(*target, channel_options);
    if (!channel.ok()) {
      std::cerr << "negrasp-gateway: --upstream_ca/--upstream_cert/--upstream_key: "
                << channel.status() << std::endl;
      return 2;
    }
    channels.push_back(*std::move(channel));
  }
  gateway::GatewayService service(options, &host, v1::InstructionParser::NewStub(channels[0]),
                                  v1::PartGrounding::NewStub(channels[1]),
                                  v1::GraspSampler::NewStub(channels[2]),
                                  v1::PhysicsValidator::NewStub(channels[3]), &host.metrics());
  host.AddService(&service, "negrasp.v1.GraspGateway");
  if (absl::Status s = host.Start(); !s.ok()) {
    std::cerr << "negrasp-gateway: " << s << std::endl;
    return 1;
  }
  // The gateway holds no model; it serves as soon as it listens. Downstream health is the
  // launcher's and the orchestrator's concern (each worker has its own probe).
  host.SetServing(true);
  return host.WaitForShutdown();
}
