// negrasp-physics: the PhysicsValidator service (ODE, the Isaac Gym protocol of
// DexGraspNet; common/physics/protocol.h). Health stays NOT_SERVING until ODE
// is initialised and a warm-up validation has run.
#include <grpcpp/grpcpp.h>

#include <iostream>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "common/geometry/primitives.h"
#include "common/physics/physics_validator.h"
#include "common/rpc/server.h"
#include "services/physics/physics_service.h"

ABSL_FLAG(int, threads, 0,
          "Simulation worker threads (0 = the machine's cores, at most 6: one "
          "per direction)");

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  negrasp::rpc::ServiceHost host(negrasp::rpc::ServerOptionsFromFlags("physics"));
  negrasp::physics::OdeValidatorOptions options;
  options.num_threads = absl::GetFlag(FLAGS_threads);
  auto validator = negrasp::physics::NewOdePhysicsValidator(options);
  negrasp::physics::PhysicsValidator* raw = validator.get();
  negrasp::physics_service::PhysicsService service(&host, std::move(validator));
  host.AddService(&service, "negrasp.v1.PhysicsValidator");
  if (absl::Status s = host.Start(); !s.ok()) {
    std::cerr << "negrasp-physics: " << s << std::endl;
    return 1;
  }
  // Warm-up: one empty-handed pose beside a small box exercises ODE, FCL and
  // the pool.
  {
    const negrasp::geometry::TriangleMesh box =
        negrasp::geometry::MakeBox(Eigen::Vector3f(0.02f, 0.02f, 0.02f));
    negrasp::physics::GraspPose pose{};
    pose[0] = 0.3;
    negrasp::physics::SimConfig config;
    config.steps = 2;
    auto warm = raw->Validate(box, {pose}, config);
    if (!warm.ok()) {
      std::cerr << "negrasp-physics: warm-up failed: " << warm.status() << std::endl;
      return 1;
    }
  }
  host.SetServing(true);
  return host.WaitForShutdown();
}
