#pragma once
// Scene export for inspecting grasps: one coloured PLY holding the object (a colour per part,
// forbidden parts in red) and the posed ShadowHand collision mesh in grey. Opens in MeshLab,
// Blender, CloudCompare.
//
//   RETURN_IF_ERROR(WriteScenePly("/tmp/grasp.ply", mesh, {mug_handle_label}, pose28));
//
// Point clouds are written as small tetrahedra (edge ~ marker_size_m) so every viewer shows them.

#include <string>
#include <vector>

#include "absl/container/flat_hash_set.h"
#include "absl/status/status.h"
#include "common/geometry/triangle_mesh.h"

namespace negrasp::hand {

struct SceneExportOptions {
  double marker_size_m = 0.002;  // tetrahedron size for point clouds
  int hand_segments = 16;        // capsule tessellation
};

// Object mesh coloured by face label. pose28 may be null (object only).
absl::Status WriteScenePly(const std::string& path, const geometry::TriangleMesh& object,
                           const absl::flat_hash_set<int>& forbidden_labels, const double* pose28,
                           const SceneExportOptions& options = {});
// Object point cloud coloured by `labels` (one per point; empty = uniform colour).
absl::Status WriteScenePly(const std::string& path, const geometry::PointCloud& object,
                           const absl::flat_hash_set<int>& forbidden_labels, const double* pose28,
                           const SceneExportOptions& options = {});

}  // namespace negrasp::hand
