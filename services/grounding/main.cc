// negrasp-grounding: labels object points with part names (Find3D's role, paper Sec. 3.2).
// Until the part-grounding issue lands, Ground answers UNIMPLEMENTED saying what is missing.
#include <grpcpp/grpcpp.h>

#include <iostream>

#include "absl/flags/parse.h"
#include "common/rpc/server.h"
#include "grounding.grpc.pb.h"

namespace {
class PlaceholderGrounding final : public negrasp::v1::PartGrounding::Service {
  grpc::Status Ground(grpc::ServerContext*, const negrasp::v1::GroundRequest*,
                      negrasp::v1::GroundResponse*) override {
    return grpc::Status(grpc::StatusCode::UNIMPLEMENTED,
                        "grounding: the learned point labeller is not built yet (issue: "
                        "part-grounding service)");
  }
};
}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  negrasp::rpc::ServiceHost host(negrasp::rpc::ServerOptionsFromFlags("grounding"));
  PlaceholderGrounding service;
  host.AddService(&service, "negrasp.v1.PartGrounding");
  if (absl::Status s = host.Start(); !s.ok()) {
    std::cerr << "negrasp-grounding: " << s << std::endl;
    return 1;
  }
  host.SetServing(true);
  return host.WaitForShutdown();
}
