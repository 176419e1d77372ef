#include "services/sampler/selection_geometry.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <limits>
#include <vector>

#include "common/hand/hand_object.h"
#include "common/hand/shadow_hand.h"

namespace negrasp::sampler {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Links whose distance to the object measures "closeness" in the final selection: the palm and
// the five distal links, the parts of a hand that hold an object.
constexpr int kHoldingLinks[] = {hand::kPalm,     hand::kFfDistal, hand::kMfDistal,
                                 hand::kRfDistal, hand::kLfDistal, hand::kThDistal};

}  // namespace

float SignedForbiddenClearance(const geometry::PointKdTree& forbidden, const double* pose28) {
  if (forbidden.empty()) return kInf;
  const double depth_m = hand::MaxObjectPointDepthInHand(forbidden, pose28);
  if (depth_m > 0.0) return -static_cast<float>(depth_m);
  const hand::SurfacePointDistances d = hand::SurfacePointDistancesToCloud(forbidden, pose28);
  float clearance_m = kInf;
  for (float v : d.distance_m) clearance_m = std::min(clearance_m, v);
  return clearance_m;
}

steering::ParticleGeometry SelectionGeometry(const geometry::PointKdTree& forbidden,
                                             const geometry::PointKdTree& object,
                                             const double* pose28) {
  steering::ParticleGeometry g;
  g.clearance_m = SignedForbiddenClearance(forbidden, pose28);
  const hand::SurfacePointDistances d_o = hand::SurfacePointDistancesToCloud(object, pose28);
  const std::vector<int>& link_of_point = hand::ShadowHandModel::Default().surface_point_links();
  std::array<float, hand::kNumLinks> link_min;
  link_min.fill(kInf);
  for (size_t p = 0; p < d_o.distance_m.size(); ++p) {
    float& m = link_min[link_of_point[p]];
    m = std::min(m, d_o.distance_m[p]);
  }
  float sum = 0;
  for (int link : kHoldingLinks) sum += link_min[link];
  g.object_distance_m = sum / static_cast<float>(std::size(kHoldingLinks));
  return g;
}

}  // namespace negrasp::sampler
