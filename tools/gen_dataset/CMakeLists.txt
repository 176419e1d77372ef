# NegGrasp construction and statistics on dataset records (no geometry needed).
negrasp_library(NAME negrasp_neggrasp_builder
  SOURCES neggrasp_builder.cc dataset_stats.cc
  DEPS negrasp_dataset negrasp_instructions absl::strings absl::str_format)
negrasp_test(NAME neggrasp_builder_test SOURCES neggrasp_builder_test.cc
  DEPS negrasp_neggrasp_builder)

# Grasp synthesis and the generator need the hand model and the procedural objects.
if(TARGET negrasp_hand_object AND TARGET negrasp_objects)
  negrasp_library(NAME negrasp_gen_dataset
    SOURCES grasp_synth.cc generate.cc real_data.cc
    DEPS negrasp_neggrasp_builder negrasp_hand_object negrasp_hand_kinematics negrasp_objects
         negrasp_refine negrasp_geometry negrasp_status negrasp_ontology nlohmann_json::nlohmann_json absl::strings
         absl::str_format absl::synchronization)
  # The ODE stability test as the synthesiser's filter and as an audit of existing datasets.
  negrasp_library(NAME negrasp_gen_physics
    SOURCES physics_check.cc
    DEPS negrasp_gen_dataset negrasp_physics negrasp_objects negrasp_dataset
         nlohmann_json::nlohmann_json absl::strings absl::str_format)
  negrasp_executable(NAME negrasp-gen-dataset SOURCES main.cc
    DEPS negrasp_gen_dataset negrasp_gen_physics)
  negrasp_executable(NAME negrasp-render-grasps SOURCES render_grasps.cc
    DEPS negrasp_dataset negrasp_hand_kinematics negrasp_png absl::flags absl::flags_parse
         absl::flags_usage absl::strings)
  # It starts the real binary.
  negrasp_test(NAME render_grasps_test SOURCES render_grasps_test.cc DEPS negrasp_testing)
  add_dependencies(render_grasps_test negrasp-render-grasps)
  negrasp_test(NAME real_data_test SOURCES real_data_test.cc DEPS negrasp_gen_dataset)
  negrasp_test(NAME generate_test SOURCES generate_test.cc DEPS negrasp_gen_dataset TIMEOUT 120)
  negrasp_test(NAME physics_check_test SOURCES physics_check_test.cc
    DEPS negrasp_gen_physics negrasp_physics_testing negrasp_testing TIMEOUT 180)
endif()
