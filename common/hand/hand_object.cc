#include "common/hand/hand_object.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace negrasp::hand {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Bounding sphere of a shape in its link frame.
void BoundingSphere(const CollisionShape& s, Eigen::Vector3d* center, double* radius) {
  if (s.type == CollisionShape::Type::kCapsule) {
    *center = Eigen::Vector3d(0, 0, 0.5 * s.length_m);
    *radius = 0.5 * s.length_m + s.radius_m;
  } else {
    *center = s.center_m;
    *radius = s.half_extents_m.norm();
  }
}

}  // namespace

PosedShapes PoseCollisionShapes(const double* pose28) {
  const ShadowHandModel& hand = ShadowHandModel::Default();
  const auto links = hand.LinkTransformsEigen(pose28);
  PosedShapes out;
  for (const CollisionShape& s : hand.CollisionShapes()) {
    const Eigen::Isometry3d& t = links[s.link];
    if (s.type == CollisionShape::Type::kCapsule) {
      out.capsules.push_back(
          {t * Eigen::Vector3d::Zero(), t * Eigen::Vector3d(0, 0, s.length_m), s.radius_m});
      out.capsule_links.push_back(s.link);
    } else {
      geometry::OrientedBox box;
      box.pose = t * Eigen::Translation3d(s.center_m);
      box.half_extents_m = s.half_extents_m;
      out.boxes.push_back(box);
      out.box_links.push_back(s.link);
    }
  }
  return out;
}

HandMeshPenetration HandPenetrationIntoMesh(const geometry::MeshCollider& object,
                                            const double* pose28) {
  const PosedShapes shapes = PoseCollisionShapes(pose28);
  HandMeshPenetration out;
  out.link_signed_distance_m.fill(kInf);
  auto record = [&out](int link, double signed_distance) {
    out.link_signed_distance_m[link] = std::min(out.link_signed_distance_m[link], signed_distance);
    if (-signed_distance > out.max_depth_m) {
      out.max_depth_m = -signed_distance;
      out.deepest_link = link;
    }
  };
  for (size_t i = 0; i < shapes.capsules.size(); ++i) {
    record(shapes.capsule_links[i], object.SignedDistance(shapes.capsules[i]));
  }
  for (size_t i = 0; i < shapes.boxes.size(); ++i) {
    record(shapes.box_links[i], object.SignedDistance(shapes.boxes[i]));
  }
  out.min_signed_distance_m =
      *std::min_element(out.link_signed_distance_m.begin(), out.link_signed_distance_m.end());
  return out;
}

double MaxObjectPointDepthInHand(const geometry::PointKdTree& object_points, const double* pose28,
                                 int* deepest_link) {
  const ShadowHandModel& hand = ShadowHandModel::Default();
  const auto links = hand.LinkTransformsEigen(pose28);
  double deepest = 0.0;
  int link_of_deepest = kNoLink;
  for (const CollisionShape& s : hand.CollisionShapes()) {
    Eigen::Vector3d center;
    double radius;
    BoundingSphere(s, &center, &radius);
    const Eigen::Isometry3d& t = links[s.link];
    const Eigen::Isometry3d inv = t.inverse();
    const Eigen::Vector3f world_center = (t * center).cast<float>();
    for (int idx : object_points.WithinRadius(world_center, static_cast<float>(radius))) {
      const Eigen::Vector3d local = inv * object_points.points()[idx].cast<double>();
      const double depth = -SignedDistanceToShape(s, local);
      if (depth > deepest) {
        deepest = depth;
        link_of_deepest = s.link;
      }
    }
  }
  if (deepest_link) *deepest_link = link_of_deepest;
  return deepest;
}

LinkContacts LinkContactsWithCloud(const geometry::PointKdTree& object_points, const double* pose28,
                                   double threshold_m) {
  const ShadowHandModel& hand = ShadowHandModel::Default();
  LinkContacts out;
  out.min_distance_m.fill(kInf);
  out.nearest_point.fill(-1);
  out.in_contact.fill(false);
  if (object_points.empty()) return out;
  const auto links = hand.LinkTransformsEigen(pose28);
  // Upper bound per link from its surface points (they lie on the link's surface).
  const auto& local = hand.surface_points_local();
  const auto& point_links = hand.surface_point_links();
  std::array<double, kNumLinks> bound;
  bound.fill(kInf);
  for (size_t i = 0; i < local.size(); ++i) {
    const int l = point_links[i];
    float d;
    const int idx = object_points.Nearest((links[l] * local[i]).cast<float>(), &d);
    if (d < bound[l]) {
      bound[l] = d;
      out.min_distance_m[l] = d;
      out.nearest_point[l] = idx;
    }
  }
  // Exact refinement: every object point within `bound` of a shape's surface lies within
  // bounding radius + bound of its centre. Far links (bound > kRefineLimit) keep the surface-
  // point estimate, whose error is below the point spacing (~1 cm) and irrelevant at that range.
  constexpr double kRefineLimit_m = 0.03;
  const double refine_limit = std::max(kRefineLimit_m, 2.0 * threshold_m);
  const auto& shapes = hand.CollisionShapes();
  for (int l = 0; l < kNumLinks; ++l) {
    if (!(bound[l] <= refine_limit)) continue;
    const Eigen::Isometry3d inv = links[l].inverse();
    for (const CollisionShape& s : shapes) {
      if (s.link != l) continue;
      Eigen::Vector3d center;
      double radius;
      BoundingSphere(s, &center, &radius);
      const Eigen::Vector3f world_center = (links[l] * center).cast<float>();
      for (int idx : object_points.WithinRadius(world_center,
                                                static_cast<float>(radius + bound[l]) + 1e-6f)) {
        const Eigen::Vector3d p = inv * object_points.points()[idx].cast<double>();
        // Distance to the link's surface: min over the link's shapes.
        double d = kInf;
        for (const CollisionShape& t : shapes) {
          if (t.link == l) d = std::min(d, SignedDistanceToShape(t, p));
        }
        if (d < out.min_distance_m[l]) {
          out.min_distance_m[l] = d;
          out.nearest_point[l] = idx;
        }
      }
    }
  }
  for (int l = 0; l < kNumLinks; ++l) {
    out.in_contact[l] = out.min_distance_m[l] < threshold_m;
    out.num_links_in_contact += out.in_contact[l];
  }
  return out;
}

std::vector<std::array<double, kNumLinks>> LinkDistancesPerPart(const geometry::PointCloud& object,
                                                                const double* pose28) {
  int max_label = -1;
  for (int l : object.labels) max_label = std::max(max_label, l);
  std::vector<std::vector<Eigen::Vector3f>> part_points(max_label + 1);
  for (size_t i = 0; i < object.labels.size() && i < object.points.size(); ++i) {
    if (object.labels[i] >= 0) part_points[object.labels[i]].push_back(object.points[i]);
  }
  std::vector<std::array<double, kNumLinks>> out(part_points.size());
  for (size_t p = 0; p < part_points.size(); ++p) {
    geometry::PointKdTree tree(std::move(part_points[p]));
    out[p] = LinkContactsWithCloud(tree, pose28, 0.0).min_distance_m;
  }
  return out;
}

SurfacePointDistances SurfacePointDistancesToCloud(const geometry::PointKdTree& object_points,
                                                   const double* pose28) {
  const ShadowHandModel& hand = ShadowHandModel::Default();
  const std::vector<Eigen::Vector3d> points = hand.SurfacePointsEigen(pose28);
  SurfacePointDistances out;
  out.distance_m.resize(points.size());
  out.nearest_point.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    out.nearest_point[i] = object_points.Nearest(points[i].cast<float>(), &out.distance_m[i]);
  }
  return out;
}

}  // namespace negrasp::hand
