# The summary, the enum flags, the scene and the --object file reader are a library so their
# tests need no server.
negrasp_library(NAME negrasp_cli_lib SOURCES enum_flag.cc summary.cc grasp_scene.cc object_file.cc
  DEPS negrasp_proto negrasp_convert negrasp_geometry negrasp_objects negrasp_hand_object
       negrasp_scene absl::status absl::statusor absl::strings absl::str_format)
negrasp_executable(NAME negrasp-cli SOURCES main.cc
  DEPS negrasp_cli_lib negrasp_rpc_client negrasp_proto negrasp_convert negrasp_geometry CURL::libcurl
       absl::flags absl::flags_parse absl::flags_usage)
negrasp_test(NAME cli_test SOURCES enum_flag_test.cc summary_test.cc grasp_scene_test.cc
  object_file_test.cc
  DEPS negrasp_cli_lib)
# The real binary against the real services.
negrasp_test(NAME cli_integration_test SOURCES cli_integration_test.cc TIMEOUT 300
  LABELS integration
  DEPS negrasp_test_cluster negrasp_testing negrasp_scene negrasp_geometry negrasp_hand_kinematics
       absl::strings)
# The real binary's flag listing: no server flag leaks into it.
negrasp_test(NAME cli_flags_test SOURCES cli_flags_test.cc DEPS negrasp_testing)
add_dependencies(cli_flags_test negrasp-cli)
