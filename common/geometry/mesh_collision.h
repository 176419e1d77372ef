#pragma once
// MeshCollider: distance and penetration queries between one triangle mesh and convex primitives
// (capsules, oriented boxes), backed by FCL 0.7 (an OBBRSS bounding-volume hierarchy built once).
//
//   ASSIGN_OR_RETURN(auto collider, MeshCollider::Create(object_mesh));
//   double d = collider->Distance(Capsule{a, b, 0.01});          // 0 when touching/overlapping
//   double depth = collider->PenetrationDepth(Capsule{a, b, 0.01}); // 0 when apart
//   double sd = collider->SignedDistance(Capsule{a, b, 0.01});   // >0 apart, <0 penetrating
//
// Penetration depth, for a primitive whose core (capsule segment end points, box centre) lies
// outside the mesh, is the depth of the mesh surface inside the primitive: the largest shrink of
// the primitive (radius, or half extents, minus d) that still meets the surface, found by
// bisection over fcl::collide to 10 microns; exact for shallow contacts (a capsule 5 mm into a
// face reports 5 mm). When a core point is inside a watertight mesh (ray-parity test), the depth
// is the radius (smallest half extent) plus the largest distance of such a point below the
// surface, which also covers primitives wholly inside (FCL sees a mesh as a surface, so those
// touch no triangle). The depth grows monotonically as a primitive is pushed in. FCL's own
// contact depths are not used (libccd's MPR reports depths along the centre direction, several
// times too large for face contacts).
//
// Library: negrasp_mesh_collision (links FCL; plain geometry users need not).
// Thread safety: const queries may run concurrently (each builds its own FCL request objects).
// What it is not: a broadphase over many meshes.

#include <Eigen/Geometry>
#include <memory>

#include "absl/status/statusor.h"
#include "common/geometry/triangle_mesh.h"

namespace negrasp::geometry {

// Points within radius_m of segment [a, b] (metres, mesh frame).
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

// Box with the given half extents around `pose` (pose maps box frame -> mesh frame).
struct OrientedBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
};

class MeshCollider {
 public:
  // InvalidArgument for an invalid or empty mesh. Watertightness is recorded (inside tests are
  // only used for watertight meshes).
  static absl::StatusOr<std::unique_ptr<MeshCollider>> Create(const TriangleMesh& mesh);
  ~MeshCollider();
  MeshCollider(const MeshCollider&) = delete;
  MeshCollider& operator=(const MeshCollider&) = delete;

  // Minimum distance (m) between the surfaces; 0 when they touch or overlap. Optional closest
  // points (on the mesh, on the primitive) when apart.
  double Distance(const Capsule& capsule, Eigen::Vector3d* on_mesh = nullptr,
                  Eigen::Vector3d* on_shape = nullptr) const;
  double Distance(const OrientedBox& box, Eigen::Vector3d* on_mesh = nullptr,
                  Eigen::Vector3d* on_shape = nullptr) const;
  // Penetration depth (m) >= 0; 0 when apart.
  double PenetrationDepth(const Capsule& capsule) const;
  double PenetrationDepth(const OrientedBox& box) const;
  // Distance when apart, minus the penetration depth when overlapping.
  double SignedDistance(const Capsule& capsule) const;
  double SignedDistance(const OrientedBox& box) const;

  // Ray-parity point-in-mesh test (meaningful for watertight meshes; false otherwise).
  bool Contains(const Eigen::Vector3d& point) const;
  // The same test by brute force over all triangles (reference for tests; O(faces)).
  bool ContainsBruteForce(const Eigen::Vector3d& point) const;
  bool watertight() const { return watertight_; }
  const TriangleMesh& mesh() const { return mesh_; }

 private:
  struct Impl;
  MeshCollider(TriangleMesh mesh, bool watertight, std::unique_ptr<Impl> impl);
  TriangleMesh mesh_;
  bool watertight_ = false;
  std::unique_ptr<Impl> impl_;
};

}  // namespace negrasp::geometry
