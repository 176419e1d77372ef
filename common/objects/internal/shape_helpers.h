#pragma once
// What the per-category shape builders (internal to common/objects) share: the placement
// transforms, the solid of revolution and box in this code's double-precision types, the
// smoothstep ramp, and the segment counts around an axis.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "common/geometry/triangle_mesh.h"

namespace negrasp::objects::internal {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;

// Segments around the axis: vessels get more, small parts fewer.
inline constexpr int kSegLarge = 48;
inline constexpr int kSegSmall = 24;

Eigen::Affine3f Tr(const V3& t);
Eigen::Affine3f Tr(double x, double y, double z);
// Maps local +z onto +x (solids of revolution lying along x).
Eigen::Affine3f AlongX();
// Maps local +z onto +y.
Eigen::Affine3f AlongY();
// Rotation about +z.
Eigen::Affine3f RotZ(double angle_rad);
// Maps local +y onto +z (extruded polygons drawn in (x, height) standing up in the xz-plane).
Eigen::Affine3f StandUp();

// Solid of revolution of the (r, z) profile about +z, placed by `transform`.
geometry::TriangleMesh Rev(const std::vector<V2>& profile_rz, int segments,
                           const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
geometry::TriangleMesh Box(const V3& centre, const V3& half_extents);

// 0 below s = 0, 1 above s = 1, the cubic 3s^2 - 2s^3 between.
double Smoothstep(double s);

}  // namespace negrasp::objects::internal
