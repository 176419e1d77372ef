#include "services/gateway/example_object.h"

#include "absl/strings/str_cat.h"
#include "common/convert/convert.h"
#include "common/geometry/triangle_mesh.h"
#include "common/objects/objects.h"
#include "common/ontology/ontology.h"
#include "common/status/field_error.h"

namespace negrasp::gateway {

absl::Status CompleteObject(uint64_t example_seed, int mesh_sample_points,
                            v1::ObjectModel* object) {
  const bool has_points = object->points().xyz_size() > 0;
  const bool has_mesh = object->mesh().triangles_size() > 0;
  if (!has_points && !has_mesh) {
    // The built-in procedural example of the category (the README's example object). Its part
    // labels are not passed on: grounding must find the forbidden part from language alone.
    const ontology::CategorySpec* spec = ontology::FindCategory(object->category());
    if (spec == nullptr) {
      return status::InvalidField(
          "object", absl::StrCat("neither mesh nor points given, and '", object->category(),
                                 "' is not a built-in example category"));
    }
    absl::StatusOr<objects::ObjectInstance> instance =
        objects::MakeObject(spec->name, example_seed);
    if (!instance.ok()) return instance.status();
    convert::MeshToProto(instance->mesh, object->mutable_mesh());
    const geometry::PointCloud cloud =
        objects::SampleObjectPoints(*instance, mesh_sample_points, example_seed + 1);
    convert::CloudToProto(cloud, object->mutable_points());
    if (object->id().empty()) object->set_id(instance->id);
    return absl::OkStatus();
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
