negrasp_executable(NAME negrasp-cli SOURCES main.cc
  DEPS negrasp_rpc negrasp_proto negrasp_convert negrasp_geometry CURL::libcurl
       absl::flags absl::flags_parse absl::flags_usage)
