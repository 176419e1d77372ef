negrasp_library(NAME negrasp_testing SOURCES service_process.cc
  DEPS negrasp_proto gRPC::grpc++ CURL::libcurl absl::status absl::statusor absl::strings)
