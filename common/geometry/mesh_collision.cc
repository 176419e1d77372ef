#include "common/geometry/mesh_collision.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/status/status_macros.h"
#include "fcl/geometry/bvh/BVH_model.h"
#include "fcl/geometry/shape/box.h"
#include "fcl/geometry/shape/capsule.h"
#include "fcl/geometry/shape/sphere.h"
#include "fcl/math/bv/OBBRSS.h"
#include "fcl/narrowphase/collision.h"
#include "fcl/narrowphase/collision_object.h"
#include "fcl/narrowphase/distance.h"

namespace negrasp::geometry {
namespace {

// One primitive as FCL sees it, optionally shrunk by `shrink` metres (its inner parallel body:
// the capsule radius or the box half extents minus `shrink`).
struct ShapeQuery {
  bool is_capsule = true;
  Capsule capsule;
  OrientedBox box;
  // Largest shrink that leaves a non-empty body: the radius, or the smallest half extent.
  double half_thickness() const {
    return is_capsule ? capsule.radius_m : box.half_extents_m.minCoeff();
  }
  std::vector<Eigen::Vector3d> probes() const {
    if (is_capsule) return {capsule.a, capsule.b};
    return {box.pose.translation()};
  }
  std::shared_ptr<fcl::CollisionGeometryd> Geometry(double shrink) const {
    // FCL needs a positive size; 1 micron is the floor.
    constexpr double kMin = 1e-6;
    if (is_capsule) {
      return std::make_shared<fcl::Capsuled>(std::max(kMin, capsule.radius_m - shrink),
                                             (capsule.b - capsule.a).norm());
    }
    const Eigen::Vector3d size = 2.0 * (box.half_extents_m.array() - shrink).max(kMin).matrix();
    return std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
  }
  fcl::Transform3d Pose() const {
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    if (!is_capsule) {
      pose.linear() = box.pose.linear();
      pose.translation() = box.pose.translation();
      return pose;
    }
    // FCL's capsule is centred at its origin along local z.
    const Eigen::Vector3d axis = capsule.b - capsule.a;
    const double length = axis.norm();
    if (length > 1e-12) {
      pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length)
                          .toRotationMatrix();
    }
    pose.translation() = 0.5 * (capsule.a + capsule.b);
    return pose;
  }
};

ShapeQuery ToQuery(const Capsule& c) {
  ShapeQuery q;
  q.is_capsule = true;
  q.capsule = c;
  return q;
}

ShapeQuery ToQuery(const OrientedBox& b) {
  ShapeQuery q;
  q.is_capsule = false;
  q.box = b;
  return q;
}

// Moller-Trumbore ray / triangle intersection; true for a hit at t > 0.
bool RayHits(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-18) return false;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) * inv > 0.0;
}

}  // namespace

struct MeshCollider::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;

  double Distance(const ShapeQuery& q, Eigen::Vector3d* on_mesh, Eigen::Vector3d* on_shape) const {
    fcl::CollisionObjectd mesh_object(bvh, fcl::Transform3d::Identity());
    fcl::CollisionObjectd shape_object(q.Geometry(0.0), q.Pose());
    fcl::DistanceRequestd request(/*enable_nearest_points=*/on_mesh != nullptr ||
                                  on_shape != nullptr);
    fcl::DistanceResultd result;
    fcl::distance(&mesh_object, &shape_object, request, result);
    if (on_mesh) *on_mesh = result.nearest_points[0];
    if (on_shape) *on_shape = result.nearest_points[1];
    return std::max(0.0, result.min_distance);
  }

  // Distance (m) from a point to the mesh surface.
  double PointDistance(const Eigen::Vector3d& p) const {
    fcl::CollisionObjectd mesh_object(bvh, fcl::Transform3d::Identity());
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = p;
    fcl::CollisionObjectd point(std::make_shared<fcl::Sphered>(1e-9), pose);
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&mesh_object, &point, request, result);
    return std::max(0.0, result.min_distance);
  }

  bool Collides(const ShapeQuery& q, double shrink) const {
    fcl::CollisionObjectd mesh_object(bvh, fcl::Transform3d::Identity());
    fcl::CollisionObjectd shape_object(q.Geometry(shrink), q.Pose());
    fcl::CollisionRequestd request;  // boolean answer, first contact suffices
    fcl::CollisionResultd result;
    fcl::collide(&mesh_object, &shape_object, request, result);
    return result.isCollision();
  }

  // Penetration as the depth of the mesh surface inside the primitive: the largest shrink of the
  // primitive (its inner parallel body) that still meets the surface, found by bisection to
  // 10 microns. Exact for shallow contacts (a capsule 5 mm into a face reports 5 mm). FCL's own
  // contact depths are not used: libccd's MPR reports depths along the centre direction (4x too
  // large for a capsule lying on a face) and the GJK/EPA solver reports 0 for face contacts.
  double Penetration(const MeshCollider& collider, const ShapeQuery& q) const {
    const double full = q.half_thickness();
    // Core inside a closed mesh (also when wholly inside, touching no triangle): the thickness to
    // the core plus how far the deepest probe lies below the surface.
    if (collider.watertight()) {
      double deepest = -1.0;
      for (const Eigen::Vector3d& p : q.probes()) {
        if (collider.Contains(p)) deepest = std::max(deepest, PointDistance(p));
      }
      if (deepest >= 0.0) return full + deepest;
    }
    if (!Collides(q, 0.0)) return 0.0;
    double lo = 0.0, hi = full;
    if (Collides(q, full - 1e-6)) return full;  // the core itself touches the surface
    while (hi - lo > 1e-5) {
      const double mid = 0.5 * (lo + hi);
      (Collides(q, mid) ? lo : hi) = mid;
    }
    return lo;
  }

  double Signed(const MeshCollider& collider, const ShapeQuery& q) const {
    const double depth = Penetration(collider, q);
    if (depth > 0.0) return -depth;
    return Distance(q, nullptr, nullptr);
  }
};

absl::StatusOr<std::unique_ptr<MeshCollider>> MeshCollider::Create(const TriangleMesh& mesh) {
  RETURN_IF_ERROR(ValidateMesh(mesh));
  if (mesh.triangles.empty()) return absl::InvalidArgumentError("MeshCollider: mesh has no faces");
  auto impl = std::make_unique<Impl>();
  impl->bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<Eigen::Vector3d> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) points.push_back(v.cast<double>());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& f : mesh.triangles) triangles.emplace_back(f[0], f[1], f[2]);
  if (impl->bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size())) !=
          fcl::BVH_OK ||
      impl->bvh->addSubModel(points, triangles) != fcl::BVH_OK ||
      impl->bvh->endModel() != fcl::BVH_OK) {
    return absl::InternalError("MeshCollider: FCL failed to build the BVH");
  }
  const bool watertight = IsWatertight(mesh);
  return std::unique_ptr<MeshCollider>(new MeshCollider(mesh, watertight, std::move(impl)));
}

MeshCollider::MeshCollider(TriangleMesh mesh, bool watertight, std::unique_ptr<Impl> impl)
    : mesh_(std::move(mesh)), watertight_(watertight), impl_(std::move(impl)) {}
MeshCollider::~MeshCollider() = default;

bool MeshCollider::Contains(const Eigen::Vector3d& point) const {
  if (!watertight_) return false;
  // Ray parity, three rays in generic directions, majority vote, so that a ray grazing an edge
  // or a vertex (counted twice or not at all) cannot flip the answer on its own. Each ray is a
  // 1-nm capsule through the BVH: fcl::collide records one contact per crossed triangle.
  static const Eigen::Vector3d kDirections[3] = {
      Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized(),
      Eigen::Vector3d(-0.6123, 0.2311, 0.7561).normalized(),
      Eigen::Vector3d(0.1379, -0.8711, -0.4713).normalized()};
  const Aabb box = BoundingBox(mesh_);
  const Eigen::Vector3d lo = box.min.cast<double>(), hi = box.max.cast<double>();
  if ((point.array() < lo.array()).any() || (point.array() > hi.array()).any()) return false;
  const double length = 2.0 * (hi - lo).norm() + 1e-3;
  fcl::CollisionObjectd mesh_object(impl_->bvh, fcl::Transform3d::Identity());
  auto ray = std::make_shared<fcl::Capsuled>(1e-9, length);
  int inside_votes = 0;
  for (const auto& d : kDirections) {
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
    pose.translation() = point + 0.5 * length * d;
    fcl::CollisionObjectd ray_object(ray, pose);
    fcl::CollisionRequestd request(/*num_max_contacts=*/std::numeric_limits<int>::max(),
                                   /*enable_contact=*/false);
    fcl::CollisionResultd result;
    fcl::collide(&mesh_object, &ray_object, request, result);
    inside_votes += static_cast<int>(result.numContacts() % 2);
  }
  return inside_votes >= 2;
}

// Brute-force reference of Contains, for tests.
bool MeshCollider::ContainsBruteForce(const Eigen::Vector3d& point) const {
  if (!watertight_) return false;
  static const Eigen::Vector3d kDirections[3] = {
      Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized(),
      Eigen::Vector3d(-0.6123, 0.2311, 0.7561).normalized(),
      Eigen::Vector3d(0.1379, -0.8711, -0.4713).normalized()};
  int inside_votes = 0;
  for (const auto& d : kDirections) {
    int hits = 0;
    for (const auto& f : mesh_.triangles) {
      hits += RayHits(point, d, mesh_.vertices[f[0]].cast<double>(),
                      mesh_.vertices[f[1]].cast<double>(), mesh_.vertices[f[2]].cast<double>());
    }
    inside_votes += hits % 2;
  }
  return inside_votes >= 2;
}

double MeshCollider::Distance(const Capsule& capsule, Eigen::Vector3d* on_mesh,
                              Eigen::Vector3d* on_shape) const {
  return impl_->Distance(ToQuery(capsule), on_mesh, on_shape);
}
double MeshCollider::Distance(const OrientedBox& box, Eigen::Vector3d* on_mesh,
                              Eigen::Vector3d* on_shape) const {
  return impl_->Distance(ToQuery(box), on_mesh, on_shape);
}
double MeshCollider::PenetrationDepth(const Capsule& capsule) const {
  return impl_->Penetration(*this, ToQuery(capsule));
}
double MeshCollider::PenetrationDepth(const OrientedBox& box) const {
  return impl_->Penetration(*this, ToQuery(box));
}
double MeshCollider::SignedDistance(const Capsule& capsule) const {
  return impl_->Signed(*this, ToQuery(capsule));
}
double MeshCollider::SignedDistance(const OrientedBox& box) const {
  return impl_->Signed(*this, ToQuery(box));
}

}  // namespace negrasp::geometry
