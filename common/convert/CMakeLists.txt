negrasp_library(NAME negrasp_convert SOURCES convert.cc DEPS negrasp_proto negrasp_geometry)
