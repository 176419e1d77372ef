# The contact-sheet PNG needs zlib (always present on Debian); without it the tool is skipped.
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  negrasp_library(NAME negrasp_object_raster
    SOURCES raster.cc
    DEPS negrasp_geometry absl::status absl::strings ZLIB::ZLIB)
  negrasp_executable(NAME export_objects
    SOURCES main.cc
    DEPS negrasp_object_raster negrasp_objects negrasp_geometry negrasp_ontology absl::flags
         absl::flags_parse absl::strings)
  negrasp_test(NAME object_raster_test
    SOURCES raster_test.cc
    DEPS negrasp_object_raster negrasp_geometry)
endif()
