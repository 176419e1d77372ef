#pragma once
// Test grasps for the physics validator, built from first principles with the
// ShadowHand FK of common/hand: the object is an analytic solid (a cylinder),
// the palm is placed against it and each finger joint is closed, proximal to
// distal, until the links it moves come within a small gap of the surface
// ("close fingers until contact", docs/design.md, Data protocol). Used by the unit tests,
// the benchmark and the service test; not part of the validator.
//
//   CylinderGrasp g = PowerGraspOnCylinder(0.03, 0.16);
//   ValidateGrasps(g.object, {g.pose});   // stable
//
// What it is not: a grasp synthesiser for the dataset (tools/ has that).

#include <Eigen/Geometry>

#include "common/geometry/triangle_mesh.h"
#include "common/physics/physics_validator.h"

namespace negrasp::physics::testing {

struct CylinderGrasp {
  geometry::TriangleMesh object;  // cylinder, axis z, centred at the origin
  GraspPose pose;
  double radius_m = 0.0;
  double height_m = 0.0;
  // Palm normal (hand -y) in the object frame: moving the hand along
  // -palm_normal backs away.
  Eigen::Vector3d palm_normal = Eigen::Vector3d::Zero();
  int links_in_contact = 0;  // links within the closing gap of the surface
};

// Signed distance (m) of a point (object frame) to the solid cylinder, axis z,
// centred.
double CylinderSignedDistance(double radius_m, double height_m, const Eigen::Vector3d& p);
// Signed distance (m) from a posed hand link's collision shapes to the cylinder
// (min over the link's shapes; sampled along capsule axes and over box
// surfaces, accurate to ~0.2 mm).
double LinkSignedDistance(const GraspPose& pose, int link, double radius_m, double height_m);

// Four fingers and the thumb wrapped around a cylinder lying across the palm
// (its axis along the palm's x), the palm 1 mm from its side.
CylinderGrasp PowerGraspOnCylinder(double radius_m, double height_m);

// A two-finger pinch: the same cylinder held only by the index finger and the
// thumb closed onto it, the palm 2 cm off its side and the other fingers
// straight and clear of it (no link but the index finger's and the thumb's
// within 6 mm).
CylinderGrasp TwoFingerPinch(double radius_m, double height_m);

// The pose moved `distance_m` along -palm_normal (away from the object), joints
// unchanged.
GraspPose MovedAway(const CylinderGrasp& grasp, double distance_m);
// All joints at zero (hand flat), same palm placement.
GraspPose Opened(const GraspPose& pose);

}  // namespace negrasp::physics::testing
