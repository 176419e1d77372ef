# PNG files through stb_image_write (Debian libstb-dev), for the tools' debugging pictures.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
negrasp_library(NAME negrasp_png SOURCES png.cc DEPS PkgConfig::STB absl::status absl::strings)
negrasp_test(NAME png_test SOURCES png_test.cc DEPS negrasp_png)
