negrasp_library(NAME negrasp_load_report SOURCES load_report.cc DEPS absl::strings absl::str_format)
negrasp_executable(NAME negrasp-bench SOURCES main.cc
  DEPS negrasp_load_report negrasp_rpc negrasp_proto negrasp_ontology absl::flags absl::flags_parse)
negrasp_test(NAME load_report_test SOURCES load_report_test.cc DEPS negrasp_load_report)
