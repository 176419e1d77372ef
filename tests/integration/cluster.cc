#include "tests/integration/cluster.h"

#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace negrasp::testing {
namespace {

absl::StatusOr<std::unique_ptr<ServiceProcess>> StartServing(const std::string& binary,
                                                             const std::vector<std::string>& args) {
  auto process = ServiceProcess::Start(binary, args);
  if (!process.ok()) return process.status();
  absl::Status serving = (*process)->WaitServing(std::chrono::seconds(60));
  if (!serving.ok())
    return absl::Status(serving.code(), absl::StrCat(binary, ": ", serving.message()));
  return process;
}

}  // namespace

absl::Status LocalCluster::Start(const ClusterOptions& options) {
  auto parser = StartServing("negrasp-parser", options.parser_args);
  if (!parser.ok()) return parser.status();
  parser_ = std::move(*parser);
  auto grounding = StartServing("negrasp-grounding", {});
  if (!grounding.ok()) return grounding.status();
  grounding_ = std::move(*grounding);
  std::vector<std::string> samplers, physics;
  for (int i = 0; i < options.sampler_replicas; ++i) {
    auto s = StartServing("negrasp-sampler", options.sampler_args);
    if (!s.ok()) return s.status();
    samplers.push_back((*s)->address());
    samplers_.push_back(std::move(*s));
  }
  for (int i = 0; options.start_physics && i < options.physics_replicas; ++i) {
    auto p = StartServing("negrasp-physics", options.physics_args);
    if (!p.ok()) return p.status();
    physics.push_back((*p)->address());
    physics_.push_back(std::move(*p));
  }
  // Without physics, point the gateway at a port nobody listens on (physics "down").
  if (physics.empty()) physics.push_back("127.0.0.1:1");
  std::vector<std::string> args = {
      "--parser=" + parser_->address(), "--grounding=" + grounding_->address(),
      "--sampler=" + absl::StrJoin(samplers, ","), "--physics=" + absl::StrJoin(physics, ",")};
  args.insert(args.end(), options.gateway_args.begin(), options.gateway_args.end());
  auto gateway = StartServing("negrasp-gateway", args);
  if (!gateway.ok()) return gateway.status();
  gateway_ = std::move(*gateway);
  return absl::OkStatus();
}

std::shared_ptr<grpc::Channel> ChannelTo(const ServiceProcess& p) {
  grpc::ChannelArguments args;
  args.SetMaxSendMessageSize(64 << 20);
  args.SetMaxReceiveMessageSize(64 << 20);
  return grpc::CreateCustomChannel(p.address(), grpc::InsecureChannelCredentials(), args);
}

std::unique_ptr<v1::GraspGateway::Stub> LocalCluster::GatewayStub() const {
  return v1::GraspGateway::NewStub(ChannelTo(*gateway_));
}

v1::GraspRequest LocalCluster::MugRequest(int particles, int steps) {
  v1::GraspRequest r;
  r.set_request_id("mug");
  r.set_instruction("Grasp the mug by the body but never touch the handle");
  r.mutable_object()->set_category("mug");
  r.set_example_seed(3);
  r.mutable_steering()->set_seed(7);
  r.mutable_steering()->set_num_particles(particles);
  r.mutable_steering()->set_num_steps(steps);
  return r;
}

double ScrapeSample(const ServiceProcess& p, const std::string& prefix) {
  auto body = HttpGet(absl::StrCat("http://127.0.0.1:", p.metrics_port(), "/metrics"));
  if (!body.ok()) return -1;
  std::istringstream lines(*body);
  std::string line;
  double total = 0;
  while (std::getline(lines, line)) {
    if (line.rfind(prefix, 0) == 0) total += std::stod(line.substr(line.rfind(' ') + 1));
  }
  return total;
}

}  // namespace negrasp::testing
