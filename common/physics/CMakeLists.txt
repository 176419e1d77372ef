# Physics validation: the Isaac Gym protocol of DexGraspNet in ODE (protocol.h).
negrasp_library(NAME negrasp_physics
  SOURCES ode_validator.cc checks.cc internal/thread_pool.cc
  DEPS negrasp_hand_kinematics negrasp_mesh_collision negrasp_geometry negrasp_status PkgConfig::ODE
       Eigen3::Eigen absl::status absl::statusor absl::strings absl::span absl::synchronization
       Threads::Threads)

# Test grasps (cylinder power grasp, pinch) built by closing the fingers with FK; shared by the
# tests, the benchmark and the service test.
negrasp_library(NAME negrasp_physics_testing
  SOURCES testing/grasp_fixtures.cc
  DEPS negrasp_physics negrasp_hand_kinematics negrasp_geometry)

negrasp_test(NAME physics_validator_test
  SOURCES physics_validator_test.cc
  DEPS negrasp_physics negrasp_physics_testing TIMEOUT 120)

negrasp_benchmark(NAME physics_bench
  SOURCES physics_bench.cc
  DEPS negrasp_physics negrasp_physics_testing)
