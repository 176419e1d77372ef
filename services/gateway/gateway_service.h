#pragma once
// GatewayService: the one service robot software calls. Grasp runs
//   parse -> ground (all flagged parts form F) -> sample -> validate (when asked)
// over one channel per downstream service (each a round_robin list of replicas with a retry
// policy for UNAVAILABLE), propagating the caller's deadline and cancellation to every hop, and
// returns every stage's output, status and timing. A failing stage names itself in the error.
// GraspStream runs a batch: one response per request, matched by request_id. No NaN or infinity
// leaves it: a stage result holding one fails the request with INTERNAL (counted in
// negrasp_gateway_nonfinite_results_total{stage} and logged with the request id).
//
// Thread safety: all methods may be called concurrently (gRPC's sync server does).

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/rpc/auth.h"
#include "negrasp/v1/gateway.grpc.pb.h"
#include "negrasp/v1/grounding.grpc.pb.h"
#include "negrasp/v1/parser.grpc.pb.h"
#include "negrasp/v1/physics.grpc.pb.h"
#include "negrasp/v1/sampler.grpc.pb.h"
#include "proto/request_limits.h"

namespace prometheus {
class Registry;
}

namespace negrasp::rpc {
class ServiceHost;
}

namespace negrasp::gateway {

// The default of GatewayOptions.min_forbidden_confidence (--min_forbidden_confidence). On the
// synthetic objects (21 categories x 5 instances of export_objects, every part forbidden in turn,
// 254 parts grounded by the shipped learned head) the most confident point of a part never fell
// below 0.672, so 0.5 changes none of them; a part whose best point is under 0.5 is at most a
// coin toss between two names. The labels backend answers confidence 1 and is never affected.
inline constexpr double kDefaultMinForbiddenConfidence = 0.5;

struct GatewayOptions {
  std::string parser_target;
  std::string grounding_target;
  std::string sampler_target;
  std::string physics_target;
  // Bounds the per-stage retry loop on UNAVAILABLE (on top of the channel's transparent retry):
  // each attempt may land on another replica via round_robin.
  int max_stage_attempts = 3;
  double retry_backoff_s = 0.05;
  // Concurrent requests of one GraspStream.
  int stream_concurrency = 8;
  // Points sampled from a mesh when the object carries none.
  int mesh_sample_points = v1::kMeshSamplePoints;
  // A forbidden part whose points all have a grounding confidence below this is treated like a
  // part with no point (FAILED_PRECONDITION unless accept_unresolved_negation). In [0, 1];
  // kDefaultMinForbiddenConfidence says why the default is what it is.
  double min_forbidden_confidence = kDefaultMinForbiddenConfidence;
  // Bearer tokens / API keys admitted; empty = authentication off.
  rpc::TokenAuthenticator auth;
};

class GatewayService final : public v1::GraspGateway::Service {
 public:
  // The stubs may point at any implementation (the tests pass real channels).
  GatewayService(GatewayOptions options, rpc::ServiceHost* host,
                 std::unique_ptr<v1::InstructionParser::StubInterface> parser,
                 std::unique_ptr<v1::PartGrounding::StubInterface> grounding,
                 std::unique_ptr<v1::GraspSampler::StubInterface> sampler,
                 std::unique_ptr<v1::PhysicsValidator::StubInterface> physics,
                 prometheus::Registry* registry);
  ~GatewayService() override;

  grpc::Status Grasp(grpc::ServerContext* context, const v1::GraspRequest* request,
                     v1::GraspResponse* response) override;
  grpc::Status GraspStream(
      grpc::ServerContext* context,
      grpc::ServerReaderWriter<v1::GraspResponse, v1::GraspRequest>* stream) override;

 private:
  struct Metrics;
  // Runs one request end to end; `deadline` is the caller's.
  absl::Status RunPipeline(grpc::ServerContext* context, const v1::GraspRequest& request,
                           v1::GraspResponse* response);
  // Logs the forbidden parts forbidden_region FIRST_PART leaves unenforced (a JSON line, event
  // "unenforced_forbidden_parts") and counts them in
  // negrasp_gateway_unenforced_constraints_total{stage="forbidden_region"}.
  void LogUnenforcedParts(grpc::ServerContext* context, const v1::GraspRequest& request,
                          const std::vector<std::string>& parts);
  // Counts a non-finite stage result in negrasp_gateway_nonfinite_results_total{stage} and logs
  // it with the request id (a JSON line, event "nonfinite_result").
  void CountNonFinite(grpc::ServerContext* context, const v1::GraspRequest& request,
                      const char* stage, absl::string_view detail);
  // A stage result with a NaN or infinity (`found` names it): counted and logged, stripped from
  // `response`; returns INTERNAL.
  absl::Status NonFinite(grpc::ServerContext* context, const v1::GraspRequest& request,
                         const char* stage, const absl::Status& found, v1::GraspResponse* response);

  GatewayOptions options_;
  rpc::ServiceHost* host_;
  std::unique_ptr<v1::InstructionParser::StubInterface> parser_;
  std::unique_ptr<v1::PartGrounding::StubInterface> grounding_;
  std::unique_ptr<v1::GraspSampler::StubInterface> sampler_;
  std::unique_ptr<v1::PhysicsValidator::StubInterface> physics_;
  std::unique_ptr<Metrics> metrics_;
};

}  // namespace negrasp::gateway
