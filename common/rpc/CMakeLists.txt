negrasp_library(NAME negrasp_rpc
  SOURCES server.cc client.cc status_convert.cc auth.cc metrics_http.cc
  DEPS negrasp_proto negrasp_status gRPC::grpc++ gRPC::grpc++_reflection
       prometheus-cpp::core nlohmann_json::nlohmann_json
       absl::flags absl::time absl::strings absl::synchronization absl::flat_hash_map)
negrasp_test(NAME auth_test SOURCES auth_test.cc DEPS negrasp_rpc)
negrasp_test(NAME rpc_client_test SOURCES client_test.cc DEPS negrasp_rpc)
negrasp_test(NAME metrics_http_test SOURCES metrics_http_test.cc DEPS negrasp_rpc negrasp_testing)
