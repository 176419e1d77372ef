negrasp_library(NAME negrasp_testing SOURCES service_process.cc source_dir.cc
  DEPS negrasp_proto gRPC::grpc++ CURL::libcurl absl::status absl::statusor absl::strings)
# SourceDir()'s fallback when $NEGRASP_SOURCE_DIR is unset.
target_compile_definitions(negrasp_testing PRIVATE NEGRASP_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
