#include "common/objects/internal/shape_helpers.h"

#include <algorithm>

#include "common/geometry/primitives.h"
#include "common/objects/internal/sweep.h"

namespace negrasp::objects::internal {

using geometry::TriangleMesh;

Eigen::Affine3f Tr(const V3& t) { return Eigen::Affine3f(Eigen::Translation3f(t.cast<float>())); }
Eigen::Affine3f Tr(double x, double y, double z) { return Tr(V3(x, y, z)); }
Eigen::Affine3f AlongX() {
  return Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(kPi / 2), Eigen::Vector3f::UnitY()));
}
Eigen::Affine3f AlongY() {
  return Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(-kPi / 2), Eigen::Vector3f::UnitX()));
}
Eigen::Affine3f RotZ(double angle_rad) {
  return Eigen::Affine3f(
      Eigen::AngleAxisf(static_cast<float>(angle_rad), Eigen::Vector3f::UnitZ()));
}
Eigen::Affine3f StandUp() {
  return Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(kPi / 2), Eigen::Vector3f::UnitX()));
}

TriangleMesh Rev(const std::vector<V2>& profile_rz, int segments,
                 const Eigen::Affine3f& transform) {
  return geometry::MakeRevolution(ToFloat(profile_rz), segments, transform);
}

TriangleMesh Box(const V3& centre, const V3& half_extents) {
  return geometry::MakeBox(half_extents.cast<float>(), Tr(centre));
}

double Smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

}  // namespace negrasp::objects::internal
