#pragma once
// PhysicsService: the negrasp.v1.PhysicsValidator gRPC service. It checks and
// converts the request (physics.proto field names in every error), runs
// common/physics's validator and exports negrasp_physics_* metrics:
//   negrasp_physics_poses_validated_total        poses simulated
//   negrasp_physics_stable_poses_total           of which stable
//   negrasp_physics_stable_share                 stable / validated since start
//   (gauge) negrasp_physics_simulation_seconds           worker seconds per
//   pose (histogram)
//   negrasp_physics_nonfinite_results_total      poses whose simulation gave a
//   NaN or infinity (answered INTERNAL in PoseResult.code)
//
//   ServiceHost host(ServerOptionsFromFlags("physics"));
//   PhysicsService service(&host, NewOdePhysicsValidator());
//   host.AddService(&service, "negrasp.v1.PhysicsValidator");
//
// What it is not: a queue; calls beyond the host's max_inflight get
// RESOURCE_EXHAUSTED.

#include <memory>

#include "absl/base/thread_annotations.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "common/physics/physics_validator.h"
#include "common/rpc/server.h"
#include "negrasp/v1/physics.grpc.pb.h"

namespace prometheus {
class Counter;
class Gauge;
class Histogram;
}  // namespace prometheus

namespace negrasp::physics_service {

// Request -> library inputs. INVALID_ARGUMENT naming the field for wrong
// lengths and coordinates beyond v1::kMaxObjectCoordinate_m; each pose's values
// (finite, joint limits after the optional clamp) get their own status, so one
// bad pose of a batch fails only itself (PoseResult.code).
struct ValidateInputs {
  geometry::TriangleMesh mesh;
  std::vector<physics::GraspPose> poses;
  std::vector<absl::Status> pose_status;         // one per pose
  std::vector<std::vector<int>> clamped_joints;  // one per pose; empty without clamp_to_limits
  physics::SimConfig config;
};
absl::StatusOr<ValidateInputs> InputsFromProto(const v1::ValidateRequest& request);
void ResultToProto(const physics::PoseResult& result, v1::PoseResult* out);

class PhysicsService final : public v1::PhysicsValidator::Service {
 public:
  PhysicsService(rpc::ServiceHost* host, std::unique_ptr<physics::PhysicsValidator> validator);

  grpc::Status Validate(grpc::ServerContext* context, const v1::ValidateRequest* request,
                        v1::ValidateResponse* response) override;

 private:
  rpc::ServiceHost* host_;
  std::unique_ptr<physics::PhysicsValidator> validator_;
  // The two totals and their ratio move together, so a scrape never sees a stale share.
  absl::Mutex share_mutex_;
  prometheus::Counter* poses_validated_ ABSL_PT_GUARDED_BY(share_mutex_);
  prometheus::Counter* stable_poses_ ABSL_PT_GUARDED_BY(share_mutex_);
  prometheus::Gauge* stable_share_ ABSL_PT_GUARDED_BY(share_mutex_);
  prometheus::Histogram* simulation_seconds_;
  prometheus::Counter* nonfinite_results_;
};

}  // namespace negrasp::physics_service
