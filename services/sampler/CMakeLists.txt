negrasp_library(NAME negrasp_sampler_lib
  SOURCES sampler_service.cc selection_geometry.cc velocity_batcher.cc
  DEPS negrasp_rpc_server negrasp_proto negrasp_convert negrasp_model negrasp_model_steering negrasp_steering negrasp_refine negrasp_hand negrasp_hand_object
       negrasp_geometry negrasp_status absl::synchronization prometheus-cpp::core ${TORCH_LIBRARIES})
negrasp_executable(NAME negrasp-sampler SOURCES main.cc
  DEPS negrasp_sampler_lib absl::flags absl::flags_parse absl::flags_usage)
negrasp_benchmark(NAME sampler_bench SOURCES sampler_bench.cc
  DEPS negrasp_sampler_lib negrasp_objects negrasp_convert absl::flags absl::flags_parse
       absl::str_format)
negrasp_test(NAME sampler_service_test SOURCES sampler_service_test.cc TIMEOUT 300
  DEPS negrasp_sampler_lib negrasp_objects negrasp_convert negrasp_testing)
# SamplerBinaryTest starts the real binary.
add_dependencies(sampler_service_test negrasp-sampler)
negrasp_test(NAME selection_geometry_test SOURCES selection_geometry_test.cc TIMEOUT 60
  DEPS negrasp_sampler_lib)
