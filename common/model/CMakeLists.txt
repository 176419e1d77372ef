# The grasp generator (paper Sec. 3.1): torch-free config/tokenizer, then the torch modules.
negrasp_library(NAME negrasp_model_config
  SOURCES model_config.cc tokenizer.cc model_dir.cc
  DEPS negrasp_status negrasp_ontology negrasp_text negrasp_hand_layout nlohmann_json::nlohmann_json
       absl::status absl::statusor
       absl::strings)
negrasp_library(NAME negrasp_model
  SOURCES modules.cc encoders.cc grasp_generator.cc cpu_runtime.cc
  DEPS negrasp_model_config ${TORCH_LIBRARIES})
# The steering's VelocityField over the DiT (common/steering/steering.h).
negrasp_library(NAME negrasp_model_steering
  SOURCES velocity_field.cc
  DEPS negrasp_model negrasp_steering)
negrasp_test(NAME model_test SOURCES model_test.cc DEPS negrasp_model_steering TIMEOUT 120)
negrasp_benchmark(NAME model_bench SOURCES model_bench.cc DEPS negrasp_model)
negrasp_test(NAME per_row_time_test SOURCES per_row_time_test.cc DEPS negrasp_model)
