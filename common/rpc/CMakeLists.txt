# Two libraries, so a client never inherits the server's flags (--listen, --tls_cert, ...): the
# client side (channels, status conversion, certificate and token files) and the server side
# (ServiceHost with its flags, bearer-token checks, the HTTP port), which builds on the client's.
negrasp_library(NAME negrasp_rpc_client
  SOURCES client.cc status_convert.cc
  DEPS negrasp_google_rpc_proto negrasp_status gRPC::grpc++ absl::status absl::statusor
       absl::strings)
negrasp_library(NAME negrasp_rpc_server
  SOURCES server.cc auth.cc metrics_http.cc
  DEPS negrasp_rpc_client negrasp_status gRPC::grpc++ gRPC::grpc++_reflection
       prometheus-cpp::core PkgConfig::CPPHTTPLIB nlohmann_json::nlohmann_json
       absl::cleanup absl::flags absl::time absl::strings absl::synchronization
       absl::flat_hash_map)
negrasp_test(NAME auth_test SOURCES auth_test.cc DEPS negrasp_rpc_server)
negrasp_test(NAME rpc_client_test SOURCES client_test.cc DEPS negrasp_rpc_client negrasp_testing)
negrasp_test(NAME metrics_http_test SOURCES metrics_http_test.cc
  DEPS negrasp_rpc_server negrasp_testing)
negrasp_test(NAME status_convert_test SOURCES status_convert_test.cc
  DEPS negrasp_rpc_client negrasp_google_rpc_proto)
