negrasp_library(NAME negrasp_geometry SOURCES point_kdtree.cc DEPS Eigen3::Eigen negrasp_status)
