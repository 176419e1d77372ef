#pragma once
// The contact-space scene the GaussianFlowField tests and benchmark steer in: a codec whose
// contact coordinates are in units of kSceneContactScale_m, sphere point sets for the object O and
// the forbidden region F, and Gaussian targets whose contact slots sit at given points.
//
//   const StateCodec codec = SceneCodec();
//   geometry::PointKdTree object(SpherePoints(2000, 0.05f));
//   GaussianTarget a = UniformTarget(0.5f);
//   SetContactSlots({{0.05f, 0, 0}, {0, 0.05f, 0}}, /*contact_std=*/0.2f, &a);

#include <Eigen/Core>
#include <vector>

#include "common/steering/gaussian_flow.h"
#include "common/steering/state_codec.h"

namespace negrasp::steering {

// Codec std of contact xyz: one normalised unit is 5 cm.
inline constexpr float kSceneContactScale_m = 0.05f;

// Contact xyz metres = kSceneContactScale_m * normalised; occupancy = 0.5 + 0.5 * normalised, so
// the normalised values +1 / −1 mean occupied / empty. Pose dimensions stay identity.
StateCodec SceneCodec();

// `n` points of a Fibonacci lattice on the sphere of radius `radius_m` about the origin, restricted
// to z >= z_min * radius_m (z_min = −1: the whole sphere).
std::vector<Eigen::Vector3f> SpherePoints(int n, float radius_m, float z_min = -1.f);

// A target with mean 0 and standard deviation `stddev` in every dimension.
GaussianTarget UniformTarget(float stddev);

// Occupies the first slots_m.size() contact slots of `target` at `slots_m` (metres) and empties the
// others; `contact_std` is the normalised spread of every slot's xyz (occupancy's is 0.1).
void SetContactSlots(const std::vector<Eigen::Vector3f>& slots_m, float contact_std,
                     GaussianTarget* target);

}  // namespace negrasp::steering
