negrasp_library(NAME negrasp_load_report SOURCES load_report.cc
  DEPS absl::strings absl::str_format absl::synchronization nlohmann_json::nlohmann_json)
negrasp_executable(NAME negrasp-bench SOURCES main.cc
  DEPS negrasp_load_report negrasp_rpc_client negrasp_proto negrasp_ontology absl::flags absl::flags_parse
  absl::flags_reflection)
negrasp_test(NAME load_report_test SOURCES load_report_test.cc DEPS negrasp_load_report)
# The revision --json records by default: the one the build was configured at.
find_package(Git QUIET)
set(_bench_revision "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE _bench_git
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _bench_git_rc)
  if(_bench_git_rc EQUAL 0 AND _bench_git)
    set(_bench_revision "${_bench_git}")
  endif()
endif()
if(TARGET negrasp-bench)
  target_compile_definitions(negrasp-bench PRIVATE NEGRASP_GIT_REVISION="${_bench_revision}")
endif()
# The bench's JSON against a real local stack, over TLS with a bearer token.
negrasp_test(NAME bench_json_test SOURCES bench_json_test.cc TIMEOUT 120 LABELS integration
  DEPS negrasp_test_cluster negrasp_testing nlohmann_json::nlohmann_json absl::strings)
