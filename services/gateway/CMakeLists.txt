negrasp_library(NAME negrasp_gateway_lib
  SOURCES gateway_service.cc request_validation.cc example_object.cc forbidden_parts.cc
  DEPS negrasp_rpc_server negrasp_proto negrasp_convert negrasp_geometry negrasp_objects negrasp_status
       negrasp_ontology
       negrasp_steering_config negrasp_refine_config prometheus-cpp::core
       nlohmann_json::nlohmann_json)
# POST /v1/grasp (proto3 JSON) on the HTTP port, through the gateway's own gRPC port.
negrasp_library(NAME negrasp_gateway_json SOURCES grasp_json.cc
  DEPS negrasp_rpc_server negrasp_rpc_client negrasp_proto negrasp_google_rpc_proto
       nlohmann_json::nlohmann_json absl::strings)
# The browser viewer at /viewer and POST /v1/scene (viewer/viewer_http.h).
add_subdirectory(viewer)
negrasp_executable(NAME negrasp-gateway SOURCES main.cc
  DEPS negrasp_gateway_lib negrasp_gateway_json negrasp_gateway_viewer absl::flags
       absl::flags_parse absl::flags_usage)
negrasp_test(NAME request_validation_test SOURCES request_validation_test.cc
  DEPS negrasp_gateway_lib)
negrasp_test(NAME forbidden_parts_test SOURCES forbidden_parts_test.cc DEPS negrasp_gateway_lib)
