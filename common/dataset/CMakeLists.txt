negrasp_library(NAME negrasp_dataset SOURCES dataset.cc
  DEPS negrasp_status negrasp_hand_layout negrasp_scores absl::status absl::statusor absl::strings
       nlohmann_json::nlohmann_json ZLIB::ZLIB)
negrasp_test(NAME dataset_test SOURCES dataset_test.cc DEPS negrasp_dataset)
