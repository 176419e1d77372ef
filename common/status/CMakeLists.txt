add_library(negrasp_status INTERFACE)
target_include_directories(negrasp_status INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(negrasp_status INTERFACE absl::status absl::statusor absl::strings absl::cord)
