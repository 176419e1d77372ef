negrasp_library(NAME negrasp_scores SOURCES scores.cc DEPS negrasp_geometry Eigen3::Eigen)
negrasp_test(NAME scores_test SOURCES scores_test.cc DEPS negrasp_scores)
