#pragma once
// Hand-object measures for a posed ShadowHand: penetration into an object mesh (FCL), exact
// depth of object points inside the hand shapes (the DexGYS penetration metric), and per-link
// contact against an object point cloud (the 4 mm contact tests of the metrics and the
// dataset's contact records).
//
//   ASSIGN_OR_RETURN(auto collider, geometry::MeshCollider::Create(object_mesh));
//   HandMeshPenetration pen = HandPenetrationIntoMesh(*collider, pose28);
//   geometry::PointKdTree tree(object_points);
//   LinkContacts contacts = LinkContactsWithCloud(tree, pose28, /*threshold_m=*/0.004);
//
// Poses are 28 doubles (docs/reference.md, ShadowHand). All functions use the plain Eigen
// path of ShadowHandModel::Default() and are thread-safe.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "common/geometry/mesh_collision.h"
#include "common/geometry/point_kdtree.h"
#include "common/geometry/triangle_mesh.h"
#include "common/hand/shadow_hand.h"

namespace negrasp::hand {

// The hand's collision shapes posed in the object frame, as geometry primitives.
struct PosedShapes {
  std::vector<geometry::Capsule> capsules;
  std::vector<int> capsule_links;
  std::vector<geometry::OrientedBox> boxes;
  std::vector<int> box_links;
};
PosedShapes PoseCollisionShapes(const double* pose28);

struct HandMeshPenetration {
  double max_depth_m = 0.0;    // max over shapes of the penetration depth, >= 0
  int deepest_link = kNoLink;  // link of that shape, kNoLink when nothing penetrates
  // Per link: signed distance (m) to the mesh (>0 apart, <0 penetrating; min over its shapes).
  std::array<double, kNumLinks> link_signed_distance_m{};
  // Minimum over links of link_signed_distance_m.
  double min_signed_distance_m = 0.0;
};
HandMeshPenetration HandPenetrationIntoMesh(const geometry::MeshCollider& object,
                                            const double* pose28);

// Exact depth (m) of the deepest object point inside any hand collision shape (0 if none is
// inside): DexGYS's penetration metric (docs/reference.md, DexGYS metrics) on object samples.
// Uses the tree to visit only points near each shape.
double MaxObjectPointDepthInHand(const geometry::PointKdTree& object_points, const double* pose28,
                                 int* deepest_link = nullptr);

struct LinkContacts {
  // Per link: minimum signed distance (m) from the link's collision surface to the object points
  // (negative when a point lies inside the shape), +inf when the cloud is empty.
  std::array<double, kNumLinks> min_distance_m{};
  // Per link: index (into the tree's points) of the object point achieving that distance, -1 if
  // none.
  std::array<int, kNumLinks> nearest_point{};
  // Per link: min_distance_m < threshold.
  std::array<bool, kNumLinks> in_contact{};
  int num_links_in_contact = 0;
};
// Exact per-link distances between the collision shapes and the object points. The hand surface
// points give an upper bound per link; candidates within that bound are then measured against
// the shapes exactly.
LinkContacts LinkContactsWithCloud(const geometry::PointKdTree& object_points, const double* pose28,
                                   double threshold_m);

// Contact record of a grasp: for each part label p in [0, max label] of a labelled object cloud,
// the exact per-link distances (m) to that part's points (LinkContactsWithCloud per part; +inf
// for parts without points). Links touching part p within 4 mm: result[p][l] < 0.004.
// REQUIRES: object.has_labels().
std::vector<std::array<double, kNumLinks>> LinkDistancesPerPart(const geometry::PointCloud& object,
                                                                const double* pose28);

// Per hand surface point (ShadowHandModel::surface_points_local order): distance (m) to the
// nearest object point and its index. The cheap approximation used by batched metrics.
struct SurfacePointDistances {
  std::vector<float> distance_m;
  std::vector<int> nearest_point;
};
SurfacePointDistances SurfacePointDistancesToCloud(const geometry::PointKdTree& object_points,
                                                   const double* pose28);

}  // namespace negrasp::hand
