negrasp_library(NAME negrasp_objects
  SOURCES objects.cc internal/shapes.cc internal/shapes_vessels.cc internal/shapes_tools.cc
          internal/shapes_wearables.cc internal/shape_helpers.cc internal/sweep.cc
  DEPS negrasp_geometry negrasp_ontology negrasp_status Eigen3::Eigen absl::status
       absl::statusor absl::strings)

negrasp_test(NAME objects_test
  SOURCES objects_test.cc
  DEPS negrasp_objects)

negrasp_benchmark(NAME objects_bench
  SOURCES objects_bench.cc
  DEPS negrasp_objects negrasp_ontology)

# Scan-like clouds (issue 22): its own library, as the view ray cast links FCL.
negrasp_library(NAME negrasp_scan_augment
  SOURCES scan_augment.cc
  DEPS negrasp_objects negrasp_mesh_collision negrasp_status Eigen3::Eigen absl::status
       absl::statusor absl::strings absl::span)

negrasp_test(NAME scan_augment_test
  SOURCES scan_augment_test.cc
  DEPS negrasp_scan_augment)
