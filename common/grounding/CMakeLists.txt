# Part grounding (paper Sec. 3.2): the torch-free core (names, validation, labels backend,
# evaluation), then the learned and TorchScript backends and the head's training.
negrasp_library(NAME negrasp_grounding_core
  SOURCES names.cc grounder.cc evaluation.cc
  DEPS negrasp_ontology negrasp_dataset negrasp_text negrasp_status Eigen3::Eigen absl::status
       absl::statusor absl::strings)
negrasp_library(NAME negrasp_grounding
  SOURCES learned_grounder.cc training.cc
  DEPS negrasp_grounding_core negrasp_model negrasp_geometry nlohmann_json::nlohmann_json
       ${TORCH_LIBRARIES})
negrasp_test(NAME grounder_test SOURCES grounder_test.cc
  DEPS negrasp_grounding_core negrasp_testing)
negrasp_test(NAME learned_grounder_test SOURCES learned_grounder_test.cc
  DEPS negrasp_grounding negrasp_testing TIMEOUT 120)
