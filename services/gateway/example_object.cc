#include "services/gateway/example_object.h"

#include "absl/strings/str_cat.h"
#include "common/convert/convert.h"
#include "common/geometry/triangle_mesh.h"

namespace negrasp::gateway {

absl::Status CompleteObject(uint64_t example_seed, int mesh_sample_points,
                            v1::ObjectModel* object) {
  const bool has_points = object->points().xyz_size() > 0;
  const bool has_mesh = object->mesh().triangles_size() > 0;
  if (!has_points && !has_mesh) {
    return absl::InvalidArgumentError(absl::StrCat(
        "object: neither mesh nor points given, and no built-in example for category '",
        object->category(), "' is available yet"));
  }
  if (!has_points) {
    const geometry::TriangleMesh mesh = convert::MeshFromProto(object->mesh());
    const geometry::PointCloud cloud =
        geometry::SampleSurface(mesh, mesh_sample_points, /*seed=*/example_seed + 1);
    convert::CloudToProto(cloud, object->mutable_points());
  }
  return absl::OkStatus();
}

}  // namespace negrasp::gateway
