#pragma once
// LocalCluster: the five real service binaries on ephemeral loopback ports for integration
// tests, with any number of sampler and physics replicas behind one gateway.
//
//   LocalCluster cluster;
//   ASSERT_TRUE(cluster.Start({.sampler_replicas = 2}).ok());
//   auto stub = cluster.GatewayStub();

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "common/testing/service_process.h"
#include "negrasp/v1/gateway.grpc.pb.h"

namespace negrasp::testing {

struct ClusterOptions {
  int sampler_replicas = 1;
  int physics_replicas = 1;
  std::vector<std::string> gateway_args;
  std::vector<std::string> parser_args;
  std::vector<std::string> sampler_args = {"--intra_op_threads=1"};
  std::vector<std::string> physics_args;
  bool start_physics = true;
};

class LocalCluster {
 public:
  absl::Status Start(const ClusterOptions& options = {});
  std::unique_ptr<v1::GraspGateway::Stub> GatewayStub() const;

  ServiceProcess& gateway() { return *gateway_; }
  ServiceProcess& parser() { return *parser_; }
  ServiceProcess& grounding() { return *grounding_; }
  ServiceProcess& sampler(int i = 0) { return *samplers_[i]; }
  ServiceProcess& physics(int i = 0) { return *physics_[i]; }
  int num_samplers() const { return static_cast<int>(samplers_.size()); }

  // The built-in example mug with "never touch the handle", seeded.
  static v1::GraspRequest MugRequest(int particles = 4, int steps = 5);

 private:
  std::unique_ptr<ServiceProcess> parser_, grounding_, gateway_;
  std::vector<std::unique_ptr<ServiceProcess>> samplers_, physics_;
};

std::shared_ptr<grpc::Channel> ChannelTo(const ServiceProcess& p);
// Reads the value of a Prometheus sample whose line starts with `prefix` (name and labels);
// -1 when the scrape fails, 0 when the sample is absent.
double ScrapeSample(const ServiceProcess& p, const std::string& prefix);

}  // namespace negrasp::testing
