// Fuzz target: the OBJ and PLY readers (meshes and point clouds) must reject any malformed byte
// string with a Status, never crash, hang or allocate without bound.
#include <cstdint>
#include <string>

#include "common/geometry/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  negrasp::geometry::ReadLimits limits;
  limits.max_vertices = 100000;
  limits.max_faces = 100000;
  (void)negrasp::geometry::ParseMeshObj(bytes, "fuzz.obj", limits);
  (void)negrasp::geometry::ParseMeshPly(bytes, "fuzz.ply", limits);
  (void)negrasp::geometry::ParsePointCloudPly(bytes, "fuzz.ply", limits);
  return 0;
}
