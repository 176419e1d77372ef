negrasp_library(NAME negrasp_objects
  SOURCES objects.cc internal/shapes.cc internal/sweep.cc
  DEPS negrasp_geometry negrasp_ontology negrasp_status Eigen3::Eigen absl::status
       absl::statusor absl::strings)

negrasp_test(NAME objects_test
  SOURCES objects_test.cc
  DEPS negrasp_objects)

negrasp_benchmark(NAME objects_bench
  SOURCES objects_bench.cc
  DEPS negrasp_objects negrasp_ontology)
