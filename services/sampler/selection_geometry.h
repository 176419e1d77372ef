#pragma once
// What the final selection (common/steering/final_selection.h, paper Sec. 3.4) sees of one posed
// ShadowHand: its signed clearance from the forbidden region F and its distance to the object.
//
//   geometry::PointKdTree forbidden(f_points), object(o_points);
//   steering::ParticleGeometry g = SelectionGeometry(forbidden, object, pose28);
//
// F is a point set (the object points grounding labelled forbidden), not a closed surface, so
// "inside F" is decided from the hand's side: a point of F inside one of the hand's collision
// shapes (exact capsule / box test, hand::MaxObjectPointDepthInHand) means the hand penetrates
// F's part. The object normals are not used for the sign: they are optional in a request, and at
// thin parts the nearest point's normal can face the wrong way, which would mark a hand beside a
// handle as inside it. A shallow penetration that falls between F's samples is missed by the
// inside test, but then the unsigned distance is already under the sample spacing, so the
// candidate still ranks among the violating ones.
//
// Poses are 28 doubles with the joints already clamped (docs/reference.md, ShadowHand).
// Thread-safe.

#include "common/geometry/point_kdtree.h"
#include "common/steering/final_selection.h"

namespace negrasp::sampler {

// ParticleGeometry::clearance_m: min over the hand surface points of the distance to F (the
// metric's d(H, F), Eq. 7) when no point of F lies inside a hand collision shape; otherwise
// minus the depth (m) of the deepest such point. +inf for an empty F.
float SignedForbiddenClearance(const geometry::PointKdTree& forbidden, const double* pose28);

// The signed clearance above and, as object_distance_m, the mean over the palm and the five
// distal links (the parts of a hand that hold an object) of each link's nearest surface-point
// distance to the object.
steering::ParticleGeometry SelectionGeometry(const geometry::PointKdTree& forbidden,
                                             const geometry::PointKdTree& object,
                                             const double* pose28);

}  // namespace negrasp::sampler
