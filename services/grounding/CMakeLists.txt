negrasp_library(NAME negrasp_grounding_service
  SOURCES grounding_service.cc
  DEPS negrasp_grounding_core negrasp_rpc_server negrasp_proto prometheus-cpp::core absl::strings)
negrasp_executable(NAME negrasp-grounding SOURCES main.cc
  DEPS negrasp_grounding_service negrasp_grounding absl::flags absl::flags_parse
       absl::flags_usage nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
# Starts the real binary (ServiceProcess); needs negrasp-grounding built.
negrasp_test(NAME grounding_service_test SOURCES grounding_service_test.cc
  DEPS negrasp_testing negrasp_objects negrasp_proto gRPC::grpc++ TIMEOUT 180 LABELS integration)
add_dependencies(grounding_service_test negrasp-grounding)
