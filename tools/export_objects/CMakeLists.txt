negrasp_library(NAME negrasp_object_raster
  SOURCES raster.cc
  DEPS negrasp_geometry)
negrasp_executable(NAME export_objects
  SOURCES main.cc
  DEPS negrasp_object_raster negrasp_png negrasp_objects negrasp_geometry negrasp_ontology
       absl::flags absl::flags_parse absl::strings)
negrasp_test(NAME object_raster_test
  SOURCES raster_test.cc
  DEPS negrasp_object_raster negrasp_geometry)
