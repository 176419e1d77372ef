#pragma once
// SamplerService: negrasp.v1.GraspSampler.Sample — Algorithm 1 (common/steering) over the
// shipped DiT (common/model), with forward kinematics of the ShadowHand (common/hand) for the
// final selection, then test-time refinement of the top candidates (common/refine) and the same
// selection among them. Each request runs its forwards in its own thread; with
// BatcherOptions::enabled the particles of concurrent requests share forward passes instead
// (velocity_batcher.h).
//
// Limits (explicit, tested): points <= kMaxPoints, prompts <= kMaxPromptChars, N <= 256,
// S <= 200 (common/steering). The service stays NOT_SERVING until a model is set.
//
// Thread safety: Sample may run concurrently; SetModel once, before serving.

#include <memory>
#include <mutex>
#include <string>

#include "absl/status/statusor.h"
#include "common/refine/refine_config.h"
#include "common/steering/steering_config.h"
#include "negrasp/v1/sampler.grpc.pb.h"
#include "proto/request_limits.h"

namespace prometheus {
class Counter;
class Registry;
}  // namespace prometheus
namespace negrasp::model {
class GraspGenerator;
}
namespace negrasp::rpc {
class ServiceHost;
}

namespace negrasp::sampler {

class VelocityBatcher;
struct BatcherOptions;

inline constexpr int kMaxPoints = v1::kMaxObjectPoints;
inline constexpr int kMaxPromptChars = v1::kMaxPromptChars;

// The request's knobs over the paper defaults (fields at zero keep the default; see
// proto/negrasp/v1/common.proto). InvalidArgument naming the field when out of range.
absl::StatusOr<steering::SteeringConfig> SteeringConfigFromProto(const v1::SteeringConfig& proto);
// The refinement knobs of a request (steering.refine; zero fields keep refine_config.h's
// defaults; mode UNSPECIFIED refines every steering mode except SINGLE). InvalidArgument naming
// the field.
absl::StatusOr<refine::RefineConfig> RefineConfigFromProto(const v1::SteeringConfig& proto);

class SamplerService final : public v1::GraspSampler::Service {
 public:
  SamplerService(rpc::ServiceHost* host, prometheus::Registry* registry);
  ~SamplerService() override;

  // Takes the loaded model and starts the batcher.
  // `prompt_b_with_a`: evaluate prompt B for every row in the A pass instead of a second pass
  // over the gated rows only (steering::SamplerOptions::BPass).
  void SetModel(std::unique_ptr<model::GraspGenerator> generator, std::string model_name,
                const BatcherOptions& batcher, bool prompt_b_with_a = false);

  grpc::Status Sample(grpc::ServerContext* context, const v1::SampleRequest* request,
                      v1::SampleResponse* response) override;

  // The whole request without gRPC (benchmarks, tests). `cancelled` may be null.
  absl::Status Run(const v1::SampleRequest& request, const std::function<bool()>& cancelled,
                   v1::SampleResponse* response);

 private:
  rpc::ServiceHost* host_;
  prometheus::Registry* registry_;
  std::unique_ptr<model::GraspGenerator> generator_;
  std::unique_ptr<VelocityBatcher> batcher_;
  std::string model_name_;
  bool prompt_b_with_a_ = false;
  prometheus::Counter* nonfinite_outputs_ = nullptr;  // null without a registry
};

}  // namespace negrasp::sampler
