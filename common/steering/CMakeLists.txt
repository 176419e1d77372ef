# Torch-free parts (config, codec, final selection): cheap for services to include and link.
negrasp_library(NAME negrasp_steering_config
  SOURCES state_codec.cc steering_config.cc final_selection.cc
  DEPS negrasp_status negrasp_scores absl::status absl::statusor absl::strings)
# Algorithm 1 (paper Sec. 3.3-3.4) over any VelocityField.
negrasp_library(NAME negrasp_steering
  SOURCES steering.cc
  DEPS negrasp_steering_config negrasp_geometry ${TORCH_LIBRARIES})
# The closed-form Gaussian flow used by tests and benchmarks (and usable by other helpers' tests).
negrasp_library(NAME negrasp_steering_gaussian_flow SOURCES gaussian_flow.cc gaussian_scene.cc
  DEPS negrasp_steering)
negrasp_test(NAME steering_config_test SOURCES steering_config_test.cc
  DEPS negrasp_steering_config TIMEOUT 60)
# One binary for Algorithm 1's tests, split by topic over steering_test_fixture.h.
negrasp_test(NAME steering_test
  SOURCES steering_churn_test.cc steering_guidance_test.cc steering_resampling_test.cc
          steering_sampler_test.cc
  DEPS negrasp_steering_gaussian_flow TIMEOUT 120)
negrasp_benchmark(NAME steering_bench SOURCES steering_bench.cc DEPS negrasp_steering_gaussian_flow)
