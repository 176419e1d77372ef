negrasp_library(NAME negrasp_scan_eval SOURCES scan_eval.cc family_eval.cc
  DEPS negrasp_grounding_core negrasp_scan_augment negrasp_objects negrasp_dataset negrasp_status
       absl::strings)
negrasp_executable(NAME negrasp-train-grounding SOURCES main.cc
  DEPS negrasp_grounding negrasp_scan_eval negrasp_dataset absl::flags absl::flags_parse
       absl::flags_usage ${TORCH_LIBRARIES})
negrasp_test(NAME scan_eval_test SOURCES scan_eval_test.cc
  DEPS negrasp_scan_eval negrasp_grounding negrasp_testing TIMEOUT 120)
