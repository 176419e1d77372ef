# Scene files for viewers: glTF binary through Debian's tinygltf (libtinygltf-dev), PLY through
# common/geometry.
find_package(TinyGLTF CONFIG REQUIRED)
negrasp_library(NAME negrasp_scene SOURCES scene.cc
  DEPS negrasp_geometry TinyGLTF::TinyGLTF absl::status absl::statusor absl::strings)
negrasp_test(NAME scene_test SOURCES scene_test.cc DEPS negrasp_scene)
