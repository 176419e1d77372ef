negrasp_library(NAME negrasp_convert SOURCES convert.cc message_checks.cc
  DEPS negrasp_proto negrasp_hand_layout negrasp_geometry negrasp_status absl::status
       absl::strings)
negrasp_test(NAME message_checks_test SOURCES message_checks_test.cc DEPS negrasp_convert)
# DexGraspNet grasp records (docs/reference.md "DexGraspNet grasp records").
negrasp_library(NAME negrasp_convert_dexgraspnet SOURCES dexgraspnet.cc
  DEPS negrasp_convert negrasp_hand_kinematics nlohmann_json::nlohmann_json Eigen3::Eigen
       absl::statusor absl::strings)
negrasp_test(NAME dexgraspnet_test SOURCES dexgraspnet_test.cc DEPS negrasp_convert_dexgraspnet)
