#pragma once
// A grasp as a scene to look at (common/scene): the object with a colour per part and its
// forbidden parts (the region F) in red, the chosen hand as the posed ShadowHand collision mesh,
// and optionally every particle's hand, translucent. Each part and each hand is its own named
// mesh ("object/mug_handle (F)", "hand", "particle 3"), so a viewer can toggle them.
//
//   ASSIGN_OR_RETURN(scene::Scene s, MakeGraspScene(mug, {handle_label}, pose28, particles));
//   RETURN_IF_ERROR(scene::WriteSceneFile(s, "grasp.glb"));   // or .ply
//
// Point clouds are drawn as small tetrahedra (edge ~ marker_size_m) so every viewer shows them.
// Poses are the 28-value grasp vector of shadow_hand.h (kPoseDim).

#include <array>
#include <vector>

#include "absl/container/flat_hash_set.h"
#include "absl/status/statusor.h"
#include "common/geometry/triangle_mesh.h"
#include "common/hand/shadow_hand.h"
#include "common/scene/scene.h"

namespace negrasp::hand {

struct SceneExportOptions {
  double marker_size_m = 0.002;  // tetrahedron size for point clouds
  int hand_segments = 16;        // capsule tessellation
  float particle_alpha = 0.2f;   // opacity of the particles' hands
};

// The colours, for tests and legends: red is reserved for F.
inline constexpr scene::Rgba kForbiddenColour = {0.86f, 0.12f, 0.12f, 1.f};
inline constexpr scene::Rgba kHandColour = {0.59f, 0.59f, 0.59f, 1.f};

using Pose = std::array<double, kPoseDim>;

// Object mesh coloured by face label (names from object.part_names, "part <label>" otherwise;
// one mesh "object" when unlabelled). `chosen` may be null (object only). INVALID_ARGUMENT for an
// invalid mesh or a non-finite pose value, naming it.
absl::StatusOr<scene::Scene> MakeGraspScene(const geometry::TriangleMesh& object,
                                            const absl::flat_hash_set<int>& forbidden_labels,
                                            const double* chosen,
                                            const std::vector<Pose>& particles = {},
                                            const SceneExportOptions& options = {});
// Object point cloud coloured by cloud.labels (empty = one colour), same otherwise.
absl::StatusOr<scene::Scene> MakeGraspScene(const geometry::PointCloud& object,
                                            const absl::flat_hash_set<int>& forbidden_labels,
                                            const double* chosen,
                                            const std::vector<Pose>& particles = {},
                                            const SceneExportOptions& options = {});

}  // namespace negrasp::hand
