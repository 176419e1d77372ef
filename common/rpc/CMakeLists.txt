negrasp_library(NAME negrasp_rpc
  SOURCES server.cc client.cc status_convert.cc auth.cc
  DEPS negrasp_proto negrasp_status gRPC::grpc++ gRPC::grpc++_reflection
       prometheus-cpp::core prometheus-cpp::pull nlohmann_json::nlohmann_json
       absl::flags absl::time absl::strings)
negrasp_test(NAME auth_test SOURCES auth_test.cc DEPS negrasp_rpc)
