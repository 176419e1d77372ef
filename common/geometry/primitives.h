#pragma once
// Watertight primitive meshes for procedural objects and hand collision shapes.
//
// Every builder returns a closed, consistently outward-wound, vertex-welded mesh (IsWatertight
// holds, SignedVolume > 0) without labels, with `transform` applied last. Conventions: axis of
// revolution is +z and solids are centred at the origin unless stated otherwise; `segments` is
// the number of vertices around the axis (clamped to >= 3), `rings` the number of subdivisions
// along a curved profile (clamped to >= 2).
//
//   TriangleMesh body = MakeCylinder(0.04, 0.10, 32);
//   TriangleMesh handle = MakeTorusSegment(0.03, 0.006, -M_PI / 2, M_PI / 2, 24, 12,
//                                          Eigen::Affine3f(Eigen::Translation3f(0.04, 0, 0)));
//
// What it is not: a CSG library; combine parts with MergeMeshes (overlapping solids stay
// separate shells, each watertight).

#include <Eigen/Geometry>
#include <vector>

#include "common/geometry/triangle_mesh.h"

namespace negrasp::geometry {

// Solid of revolution around +z of the profile (r_i, z_i), r >= 0. Ends with r > 0 are closed
// by flat caps; points with r == 0 at the ends become poles. REQUIRES: interior r > 0.
TriangleMesh MakeRevolution(const std::vector<Eigen::Vector2f>& profile_rz, int segments,
                            const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());

// Closed cylinder of radius r and height h, z in [-h/2, h/2].
TriangleMesh MakeCylinder(float radius_m, float height_m, int segments,
                          const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
// Frustum with bottom radius at z = -h/2 and top radius at z = +h/2; a radius of 0 makes a cone
// apex. REQUIRES: not both radii 0.
TriangleMesh MakeFrustum(float bottom_radius_m, float top_radius_m, float height_m, int segments,
                         const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
// Axis-aligned box with the given half extents, centred at the origin.
TriangleMesh MakeBox(const Eigen::Vector3f& half_extents_m,
                     const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
// UV sphere / ellipsoid with semi-axes `radii_m` (x, y, z), centred at the origin.
TriangleMesh MakeSphere(float radius_m, int rings, int segments,
                        const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
TriangleMesh MakeEllipsoid(const Eigen::Vector3f& radii_m, int rings, int segments,
                           const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
// Capsule: the set of points within radius of the segment z in [-L/2, L/2] (L = length_m,
// the segment length, excluding the caps). `rings` subdivides each hemisphere.
TriangleMesh MakeCapsule(float radius_m, float length_m, int rings, int segments,
                         const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
// Torus in the xy-plane around z: tube of radius minor_radius_m around the circle of radius
// major_radius_m. REQUIRES: minor < major.
TriangleMesh MakeTorus(float major_radius_m, float minor_radius_m, int major_segments,
                       int minor_segments,
                       const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
// Part of that torus between angles [begin_rad, end_rad] around z (angle 0 on +x), closed by
// flat discs at both ends: a mug handle. REQUIRES: 0 < end - begin < 2 pi.
TriangleMesh MakeTorusSegment(float major_radius_m, float minor_radius_m, float begin_rad,
                              float end_rad, int major_segments, int minor_segments,
                              const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
// Tube of constant radius along an open polyline (>= 2 points, no consecutive duplicates), flat
// caps at both ends, rotation-minimising frames. For bent handles, headphone bands, spouts.
TriangleMesh MakeTube(const std::vector<Eigen::Vector3f>& path_m, float radius_m, int segments,
                      const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());
// Prism: a simple polygon (counter-clockwise in xy, convex or not) extruded along z over
// [-thickness/2, thickness/2]. For blades, flat handles, scissors.
TriangleMesh MakeExtrudedPolygon(const std::vector<Eigen::Vector2f>& polygon_xy_m,
                                 float thickness_m,
                                 const Eigen::Affine3f& transform = Eigen::Affine3f::Identity());

}  // namespace negrasp::geometry
