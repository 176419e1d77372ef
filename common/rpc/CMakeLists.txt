negrasp_library(NAME negrasp_rpc
  SOURCES server.cc client.cc status_convert.cc
  DEPS negrasp_proto negrasp_status gRPC::grpc++ gRPC::grpc++_reflection
       prometheus-cpp::core prometheus-cpp::pull nlohmann_json::nlohmann_json
       absl::flags absl::time absl::strings)
