negrasp_executable(NAME negrasp-sampler SOURCES main.cc
  DEPS negrasp_rpc negrasp_proto absl::flags absl::flags_parse)
