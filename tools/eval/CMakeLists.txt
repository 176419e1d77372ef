negrasp_library(NAME negrasp_eval_lib SOURCES eval_cases.cc eval_plots.cc
  DEPS negrasp_dataset negrasp_objects negrasp_convert negrasp_proto negrasp_object_raster
       nlohmann_json::nlohmann_json absl::strings)
negrasp_executable(NAME negrasp-eval SOURCES eval_main.cc
  DEPS negrasp_eval_lib negrasp_metrics negrasp_hand_kinematics negrasp_hand_object negrasp_rpc negrasp_geometry
       absl::flags absl::flags_parse absl::str_format)
