#pragma once
// Fills in what the stages need from an object: the built-in procedural example of its category
// when it carries neither mesh nor points (the README's "grasp an example object"), and surface
// points sampled from the mesh when it has a mesh only.

#include <cstdint>

#include "absl/status/status.h"
#include "negrasp/v1/common.pb.h"

namespace negrasp::gateway {

// REQUIRES: `object` passed ValidateObject.
absl::Status CompleteObject(uint64_t example_seed, int mesh_sample_points, v1::ObjectModel* object);

}  // namespace negrasp::gateway
