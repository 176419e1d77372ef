# NegGrasp construction and statistics on dataset records (no geometry needed).
negrasp_library(NAME negrasp_neggrasp_builder
  SOURCES neggrasp_builder.cc dataset_stats.cc
  DEPS negrasp_dataset negrasp_instructions absl::strings absl::str_format)
negrasp_test(NAME neggrasp_builder_test SOURCES neggrasp_builder_test.cc
  DEPS negrasp_neggrasp_builder)
