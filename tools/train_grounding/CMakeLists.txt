negrasp_executable(NAME negrasp-train-grounding SOURCES main.cc
  DEPS negrasp_grounding negrasp_dataset absl::flags absl::flags_parse absl::flags_usage
       ${TORCH_LIBRARIES})
