#pragma once
// Swept solids with a varying, non-circular cross-section, and the path helpers that shape
// them: the handles, spouts, grips, finger loops and spectacle rims of the procedural objects.
//
// geometry::MakeTube sweeps a constant circle; handles need sections that change size along the
// path (a pan handle thickens towards the grip) and are wider than thick, and rims and finger
// loops need closed paths. MakeSweep covers those cases; everything else comes from
// common/geometry/primitives.h.
//
//   std::vector<Eigen::Vector3d> path = CubicBezier(p0, p0 + d0, p3 - d3, p3, 24);
//   TriangleMesh handle = MakeSweep(path, {{0.005, 0.008}}, Eigen::Vector3d::UnitY(), 16);
//
// What it is not: a general sweep with self-intersection handling. Paths must bend gently (bend
// radius above the section's in-plane semi-axis) or the rings fold over.

#include <Eigen/Core>
#include <vector>

#include "common/geometry/triangle_mesh.h"

namespace negrasp::objects::internal {

struct SweepOptions {
  int segments = 16;         // vertices around each section ring.
  double exponent = 2.0;     // superellipse exponent of the section: 2 ellipse, 4 rounded box.
  bool closed_loop = false;  // join the last ring to the first (no caps).
};

// Solid swept along `path` (>= 2 points, metres, no consecutive duplicates). The section at path
// point k is a superellipse with semi-axes semi_axes[k] = (along N, along B), where B is
// `binormal_hint` made perpendicular to the path tangent T and N = B x T; `semi_axes` holds one
// entry (used everywhere) or one per path point. Open sweeps get flat caps. The result is closed,
// outward-wound (SignedVolume > 0), unlabelled.
// REQUIRES: binormal_hint never parallel to the path tangent.
geometry::TriangleMesh MakeSweep(const std::vector<Eigen::Vector3d>& path,
                                 const std::vector<Eigen::Vector2d>& semi_axes,
                                 const Eigen::Vector3d& binormal_hint,
                                 const SweepOptions& options = {});

// `n` + 1 points of the cubic Bezier curve p0..p3 (end points included).
std::vector<Eigen::Vector3d> CubicBezier(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                         const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
                                         int n);
// `n` + 1 points from a to b.
std::vector<Eigen::Vector3d> Segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n);
// Appends `tail` to `path`, dropping tail's first point when it repeats path's last one.
void AppendPath(std::vector<Eigen::Vector3d>* path, const std::vector<Eigen::Vector3d>& tail);
// Linear ramp of semi-axes from `a` (first point) to `b` (last point) over `count` points.
std::vector<Eigen::Vector2d> RampSections(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                          int count);

// Float copies for the geometry API.
std::vector<Eigen::Vector2f> ToFloat(const std::vector<Eigen::Vector2d>& points);

}  // namespace negrasp::objects::internal
