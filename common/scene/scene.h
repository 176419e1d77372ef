#pragma once
// A scene to look at: named, coloured triangle meshes in the object frame (metres, z up), and
// the files every 3-D viewer opens. glTF binary (.glb) goes through Debian's tinygltf; PLY through
// common/geometry's writer. One mesh becomes one glTF node with one material, so a viewer can
// toggle "object/mug_handle" or "particle 3" by name, and alpha < 1 renders translucent.
//
//   scene::Scene scene;
//   scene.meshes.push_back({"hand", hand_mesh, {0.6f, 0.6f, 0.6f, 1.f}});
//   RETURN_IF_ERROR(scene::WriteSceneFile(scene, "grasp.glb"));   // or "grasp.ply"
//
// Axes: glTF is y up, the project is z up. The .glb keeps the object-frame coordinates in its
// buffers and puts them under one root node ("negrasp object frame, z up") rotated -90 degrees
// about x, so viewers show the object upright and the data stay those of the response. PLY has no
// convention and gets the object frame as is. Not a renderer, and no textures or normals (glTF
// viewers compute flat normals when none are given).

#include <array>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/geometry/triangle_mesh.h"

namespace negrasp::scene {

// Linear RGBA in [0, 1]; alpha < 1 is written as glTF alphaMode BLEND.
using Rgba = std::array<float, 4>;

struct SceneMesh {
  std::string name;
  geometry::TriangleMesh mesh;  // vertices and triangles; labels are ignored
  Rgba colour = {0.7f, 0.7f, 0.7f, 1.f};
};

struct Scene {
  std::vector<SceneMesh> meshes;
};

// The root node's rotation as a glTF quaternion (x, y, z, w): maps the project's +z to glTF +y.
inline constexpr std::array<double, 4> kZUpToYUp = {-0.70710678118654752, 0.0, 0.0,
                                                    0.70710678118654752};

// INVALID_ARGUMENT for an empty scene, a mesh with no triangles, an index out of range or a
// non-finite vertex (naming the mesh); NOT_FOUND when the file cannot be written.
absl::Status WriteGlb(const Scene& scene, const std::string& path);
// The bytes WriteGlb writes, for a server that sends the scene (the gateway's POST /v1/scene).
// INVALID_ARGUMENT as WriteGlb.
absl::StatusOr<std::string> EncodeGlb(const Scene& scene);
// One coloured PLY (alpha dropped), same checks.
absl::Status WritePly(const Scene& scene, const std::string& path);
// By extension: ".glb" or ".ply" (case-insensitive); anything else is INVALID_ARGUMENT.
absl::Status WriteSceneFile(const Scene& scene, const std::string& path);

// What a .glb holds, read back with tinygltf: for tests and tools that check a written file.
struct GlbContents {
  Scene scene;  // node names, vertices (object frame), triangles, colours
  std::array<double, 4> root_rotation = {0, 0, 0, 1};
  // Accessor min/max of each mesh's POSITION, as written in the file.
  std::vector<std::array<float, 3>> position_min, position_max;
};
// Reads meshes of triangle primitives with float VEC3 positions and uint32/uint16 indices under
// one root node (the layout WriteGlb writes). INVALID_ARGUMENT for anything else.
absl::StatusOr<GlbContents> ReadGlb(const std::string& path);

}  // namespace negrasp::scene
