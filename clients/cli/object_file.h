#pragma once
// The --object file of negrasp-cli: an OBJ or PLY mesh or point cloud with its part labels, and
// the request's object built from it, so the grounding's `labels` backend gets them.
//
// Label formats (the ones common/geometry/mesh_io.h reads and writes; README "Part labels"):
//   PLY: an int property `label` on the `vertex` or the `face` element, each label named by a
//        header line `comment part <label> <name>`, e.g. `comment part 1 mug_handle`.
//   OBJ: faces (points) grouped by `g <name>` (by `usemtl <name>`, then `o <name>`, when the file
//        has no `g`): the group name is the part of its faces.
// A labelled mesh goes out with kMeshSamplePoints surface points sampled here, each carrying its
// face's label (vertex labels are carried onto faces by majority vote of the three corners), as
// ObjectModel.point_labels and part_names; a labelled point cloud goes out as it is.
//
// Errors are INVALID_ARGUMENT naming the file: a label without a name, an element without a
// part in a file where others have one, or what the reader refuses (mesh_io.h).
//
//   ASSIGN_OR_RETURN(cli::ObjectFile file, cli::ReadObjectFile("mug.ply"));
//   cli::ObjectFileToProto(file, /*sample_seed=*/2, request.mutable_object());

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "common/geometry/triangle_mesh.h"
#include "negrasp/v1/common.pb.h"

namespace negrasp::cli {

struct ObjectFile {
  std::string path;
  // A file with faces: the mesh, with face_labels and part_names when labelled.
  geometry::TriangleMesh mesh;
  // A file without faces: the points, with labels and part_names when labelled.
  geometry::PointCloud cloud;

  bool is_mesh() const { return mesh.num_triangles() > 0; }
  bool labelled() const { return is_mesh() ? mesh.has_labels() : cloud.has_labels(); }
  const std::vector<std::string>& part_names() const {
    return is_mesh() ? mesh.part_names : cloud.part_names;
  }
};

absl::StatusOr<ObjectFile> ReadObjectFile(const std::string& path);

// Sets object's mesh or points (the mesh's sampled points with seed `sample_seed` when labelled)
// and, when labelled, point_labels and part_names.
void ObjectFileToProto(const ObjectFile& file, uint64_t sample_seed, v1::ObjectModel* object);

}  // namespace negrasp::cli
