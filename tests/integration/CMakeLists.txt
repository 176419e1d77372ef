negrasp_library(NAME negrasp_test_cluster SOURCES cluster.cc
  DEPS negrasp_testing negrasp_proto absl::strings)
negrasp_test(NAME services_integration_test SOURCES services_test.cc TIMEOUT 600 LABELS integration
  DEPS negrasp_test_cluster negrasp_reflection_client_proto negrasp_proto
       negrasp_google_rpc_proto absl::strings)
negrasp_test(NAME security_integration_test SOURCES security_test.cc TIMEOUT 300 LABELS integration
  DEPS negrasp_testing negrasp_rpc_client negrasp_proto)
negrasp_test(NAME fault_load_test SOURCES fault_load_test.cc TIMEOUT 600 LABELS integration
  DEPS negrasp_test_cluster negrasp_proto absl::strings)
negrasp_test(NAME negation_safety_test SOURCES negation_safety_test.cc TIMEOUT 300 LABELS integration
  DEPS negrasp_test_cluster negrasp_proto negrasp_objects negrasp_convert absl::str_format)
negrasp_test(NAME grasp_json_integration_test SOURCES grasp_json_test.cc TIMEOUT 300
  LABELS integration DEPS negrasp_test_cluster negrasp_testing negrasp_proto
  nlohmann_json::nlohmann_json absl::strings)
negrasp_test(NAME object_checks_integration_test SOURCES object_checks_test.cc TIMEOUT 300
  LABELS integration DEPS negrasp_test_cluster negrasp_proto absl::strings)
# The browser viewer in headless Chromium (ctest -L viewer); 11-18 s.
negrasp_test(NAME viewer_integration_test SOURCES viewer_test.cc TIMEOUT 120 LABELS integration
  DEPS negrasp_test_cluster negrasp_proto nlohmann_json::nlohmann_json absl::strings)
if(TARGET viewer_integration_test)
  set_property(TEST viewer_integration_test APPEND PROPERTY LABELS viewer)
endif()
