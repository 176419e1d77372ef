# The grasp-vector and link layout (pose_layout.h): constants only, for torch- and Eigen-free users.
add_library(negrasp_hand_layout INTERFACE)
target_include_directories(negrasp_hand_layout INTERFACE ${PROJECT_SOURCE_DIR})

# ShadowHand model (docs/reference.md, ShadowHand). The plain path needs no libtorch:
# services like physics link negrasp_hand_kinematics (+ negrasp_hand_object) only.
negrasp_library(NAME negrasp_hand_kinematics
  SOURCES shadow_hand.cc
  DEPS negrasp_hand_layout negrasp_geometry Eigen3::Eigen)

# Batched, differentiable torch path (shadow_hand_torch.cc is the one torch TU).
negrasp_library(NAME negrasp_hand
  SOURCES shadow_hand_torch.cc
  DEPS negrasp_hand_kinematics ${TORCH_LIBRARIES})

# Hand-object measures (FCL penetration, per-link contacts) and scene export.
negrasp_library(NAME negrasp_hand_object
  SOURCES hand_object.cc scene_export.cc
  DEPS negrasp_hand_kinematics negrasp_mesh_collision negrasp_scene absl::flat_hash_set)

negrasp_test(NAME hand_kinematics_test
  SOURCES hand_kinematics_test.cc
  DEPS negrasp_hand_kinematics)

negrasp_test(NAME shadow_hand_test
  SOURCES shadow_hand_test.cc
  DEPS negrasp_hand)

negrasp_test(NAME hand_object_test
  SOURCES hand_object_test.cc
  DEPS negrasp_hand_object)

negrasp_benchmark(NAME hand_bench
  SOURCES hand_bench.cc
  DEPS negrasp_hand negrasp_hand_object)
