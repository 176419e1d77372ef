#pragma once
// Internal tables of the ShadowHand model shared by shadow_hand.cc (plain path) and
// shadow_hand_torch.cc (torch path). Not part of the public API.

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "common/hand/shadow_hand.h"

namespace negrasp::hand::internal {

// Bodies: 0 is the palm; body b >= 1 carries joint b - 1 (docs/reference.md, ShadowHand tables).
inline constexpr int kNumBodies = kNumJoints + 1;

struct Body {
  const char* name;
  int parent;
  Eigen::Vector3d pos;     // offset in the parent frame, metres
  Eigen::Quaterniond rot;  // fixed rotation after the offset
  Eigen::Vector3d axis;    // joint axis in this body's frame (unit)
};

const std::array<Body, kNumBodies>& Bodies();
// Body index of each of the 17 links.
const std::array<int, kNumLinks>& LinkBodies();

std::vector<CollisionShape> BuildCollisionShapes();
// Deterministic surface points (link frames) and their links.
void BuildSurfacePoints(const std::vector<CollisionShape>& shapes,
                        std::vector<Eigen::Vector3d>* points, std::vector<int>* links);

}  // namespace negrasp::hand::internal
