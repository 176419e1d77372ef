#pragma once
// The scene of one grasp call, from its request and response: what `negrasp-cli grasp --scene`
// and `negrasp-cli scene` write, and what the Python client's save_scene() asks the CLI for.
//
//   ASSIGN_OR_RETURN(GraspScene s, GraspSceneOf(request, response, /*particles=*/true));
//   RETURN_IF_ERROR(scene::WriteSceneFile(s.scene, "grasp.glb"));
//
// The object is the request's mesh or points, or the gateway's built-in example of its category
// (objects::MakeObject(category, example_seed), as services/gateway/example_object.cc builds
// it). The response carries F's size only, not its points, so F is drawn as the object's
// labelled parts that the parser forbade; an object without part labels is drawn in one colour.

#include <string>

#include "absl/status/statusor.h"
#include "common/geometry/triangle_mesh.h"
#include "common/scene/scene.h"
#include "negrasp/v1/gateway.pb.h"

namespace negrasp::cli {

// With response.sample.lookahead (GraspRequest.return_lookahead), every recorded step's
// occupied look-ahead contacts of all particles become one mesh of small markers named
// kLookaheadMeshPrefix + step ("lookahead/step 0", ...): a viewer shows one step at a time.
inline constexpr char kLookaheadMeshPrefix[] = "lookahead/step ";
inline constexpr double kLookaheadMarker_m = 0.005;

struct GraspScene {
  scene::Scene scene;
  // One line for the user on what F in the picture is, e.g. "F drawn as object part mug_handle
  // (the grounding's F: 412 points)".
  std::string note;
};

// `particles`: add every particle of response.sample as a translucent hand (the request needs
// return_all_particles for more than the chosen one). INVALID_ARGUMENT too for look-ahead
// trajectories whose size does not match their num_steps and num_particles. `object_file`: the
// caller's mesh as read from its file (a PLY from export_objects keeps its face labels and part
// names, which the contract's Mesh drops), drawn instead of request.object when given.
// INVALID_ARGUMENT for a response without a pose or an unknown built-in category.
absl::StatusOr<GraspScene> GraspSceneOf(const v1::GraspRequest& request,
                                        const v1::GraspResponse& response, bool particles,
                                        const geometry::TriangleMesh* object_file = nullptr);

}  // namespace negrasp::cli
