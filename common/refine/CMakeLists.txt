# Test-time grasp refinement. The config is torch-free, for request checks at the gateway.
negrasp_library(NAME negrasp_refine_config
  SOURCES refine_config.cc
  DEPS negrasp_status absl::status absl::strings)
negrasp_library(NAME negrasp_refine
  SOURCES refine.cc
  DEPS negrasp_refine_config negrasp_hand_kinematics negrasp_hand_object negrasp_scores
       negrasp_geometry)
negrasp_test(NAME refine_test SOURCES refine_test.cc DEPS negrasp_refine TIMEOUT 120)
negrasp_benchmark(NAME refine_bench SOURCES refine_bench.cc DEPS negrasp_refine)
