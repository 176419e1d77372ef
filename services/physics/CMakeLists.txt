negrasp_library(NAME negrasp_physics_service
  SOURCES physics_service.cc
  DEPS negrasp_physics negrasp_rpc_server negrasp_proto negrasp_convert prometheus-cpp::core
       absl::strings)

negrasp_executable(NAME negrasp-physics SOURCES main.cc
  DEPS negrasp_physics_service negrasp_geometry absl::flags absl::flags_parse)

negrasp_test(NAME physics_service_test
  SOURCES physics_service_test.cc
  DEPS negrasp_physics_service negrasp_physics_testing negrasp_testing negrasp_proto
  TIMEOUT 120 LABELS integration)
# It starts the real binary.
add_dependencies(physics_service_test negrasp-physics)
