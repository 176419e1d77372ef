#pragma once
// MeshCollider: distance and penetration queries between one triangle mesh and convex primitives
// (capsules, oriented boxes), backed by FCL 0.7 (an OBBRSS bounding-volume hierarchy built once).
//
//   ASSIGN_OR_RETURN(auto collider, MeshCollider::Create(object_mesh));
//   double d = collider->Distance(Capsule{a, b, 0.01});          // 0 when touching/overlapping
//   double depth = collider->PenetrationDepth(Capsule{a, b, 0.01}); // 0 when apart
//   double sd = collider->SignedDistance(Capsule{a, b, 0.01});   // >0 apart, <0 penetrating
//
// Penetration depth comes from FCL's contacts between the primitive and the mesh triangles
// (fcl::collide with enable_contact) and is the largest contact depth. FCL treats a mesh as a
// surface, so a primitive wholly inside a closed mesh touches no triangle; for watertight meshes
// this is detected with a ray-parity inside test and reported as depth = distance to the surface
// + the primitive's thickness (2 r for a capsule, twice the smallest half extent for a box), an
// estimate that grows with the depth. FCL's triangle-level depths saturate near the primitive's
// radius for deep overlaps: treat depths beyond a few millimetres as "deep", not as exact.
//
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
