negrasp_library(NAME negrasp_sampler_lib
  SOURCES sampler_service.cc velocity_batcher.cc
  DEPS negrasp_rpc negrasp_proto negrasp_convert negrasp_model negrasp_model_steering negrasp_steering negrasp_hand negrasp_hand_object
       negrasp_geometry negrasp_status prometheus-cpp::core ${TORCH_LIBRARIES})
negrasp_executable(NAME negrasp-sampler SOURCES main.cc
  DEPS negrasp_sampler_lib absl::flags absl::flags_parse absl::flags_usage)
