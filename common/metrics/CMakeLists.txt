negrasp_library(NAME negrasp_metrics SOURCES metrics.cc DEPS negrasp_geometry Eigen3::Eigen)
negrasp_test(NAME metrics_test SOURCES metrics_test.cc DEPS negrasp_metrics)
