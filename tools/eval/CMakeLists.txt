# The report's figures come from plot_results.py (python3-matplotlib); the library only runs it.
negrasp_library(NAME negrasp_eval_plots SOURCES eval_plots.cc
  DEPS absl::status absl::statusor absl::strings)
if(TARGET negrasp_eval_plots)
  target_compile_definitions(negrasp_eval_plots PRIVATE NEGRASP_PYTHON="${NEGRASP_PY3}"
    NEGRASP_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_results.py")
endif()
negrasp_test(NAME eval_plots_test SOURCES eval_plots_test.cc DEPS negrasp_eval_plots)

negrasp_library(NAME negrasp_eval_lib SOURCES eval_cases.cc eval_stats.cc eval_shards.cc eval_methods.cc eval_tables.cc
  eval_merge.cc eval_scoring.cc eval_report.cc
  DEPS negrasp_dataset negrasp_objects negrasp_convert negrasp_proto negrasp_eval_plots
       negrasp_scores negrasp_hand_kinematics negrasp_hand_object negrasp_geometry
       nlohmann_json::nlohmann_json absl::strings absl::str_format)
negrasp_test(NAME eval_stats_test SOURCES eval_stats_test.cc DEPS negrasp_eval_lib TIMEOUT 60)
negrasp_test(NAME eval_shards_test SOURCES eval_shards_test.cc DEPS negrasp_eval_lib)
negrasp_test(NAME eval_methods_test SOURCES eval_methods_test.cc DEPS negrasp_eval_lib)
negrasp_test(NAME eval_tables_test SOURCES eval_tables_test.cc
  DEPS negrasp_eval_lib negrasp_steering_config)
negrasp_test(NAME eval_report_test SOURCES eval_report_test.cc DEPS negrasp_eval_lib)
negrasp_executable(NAME negrasp-eval SOURCES eval_main.cc eval_candidates.cc
  DEPS negrasp_eval_lib negrasp_rpc_client absl::flags absl::flags_parse absl::str_format)
# The shard/merge identity: the real negrasp-eval against a real local stack on data/tiny.
negrasp_test(NAME eval_shard_merge_test SOURCES eval_shard_merge_test.cc TIMEOUT 300
  LABELS integration DEPS negrasp_eval_lib negrasp_test_cluster nlohmann_json::nlohmann_json
  absl::strings)
