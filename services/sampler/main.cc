// negrasp-sampler: the steered particle sampler (Algorithm 1).
// Until the steered-sampler issue lands, Sample answers UNIMPLEMENTED saying what is missing.
#include <grpcpp/grpcpp.h>

#include <iostream>

#include "absl/flags/parse.h"
#include "common/rpc/server.h"
#include "sampler.grpc.pb.h"

namespace {
class PlaceholderSampler final : public negrasp::v1::GraspSampler::Service {
  grpc::Status Sample(grpc::ServerContext*, const negrasp::v1::SampleRequest*,
                      negrasp::v1::SampleResponse*) override {
    return grpc::Status(grpc::StatusCode::UNIMPLEMENTED,
                        "sampler: the steered sampler is not built yet (issue: "
                        "steered particle sampler)");
  }
};
}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  negrasp::rpc::ServiceHost host(negrasp::rpc::ServerOptionsFromFlags("sampler"));
  PlaceholderSampler service;
  host.AddService(&service, "negrasp.v1.GraspSampler");
  if (absl::Status s = host.Start(); !s.ok()) {
    std::cerr << "negrasp-sampler: " << s << std::endl;
    return 1;
  }
  host.SetServing(true);
  return host.WaitForShutdown();
}
