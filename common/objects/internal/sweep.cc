#include "common/objects/internal/sweep.h"

#include <algorithm>
#include <cmath>

namespace negrasp::objects::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// sign(c) * |c|^(2 / exponent): the superellipse parameterisation.
double SuperPow(double c, double exponent) {
  const double m = std::pow(std::abs(c), 2.0 / exponent);
  return c < 0.0 ? -m : m;
}

}  // namespace

geometry::TriangleMesh MakeSweep(const std::vector<Eigen::Vector3d>& path,
                                 const std::vector<Eigen::Vector2d>& semi_axes,
                                 const Eigen::Vector3d& binormal_hint,
                                 const SweepOptions& options) {
  geometry::TriangleMesh mesh;
  const int m = static_cast<int>(path.size());
  if (m < 2 || semi_axes.empty()) return mesh;
  const int seg = std::max(options.segments, 3);
  const bool closed = options.closed_loop && m >= 3;

  for (int k = 0; k < m; ++k) {
    // Central-difference tangent; one-sided at the ends of an open path.
    Eigen::Vector3d prev = path[k], next = path[k];
    if (closed) {
      prev = path[(k + m - 1) % m];
      next = path[(k + 1) % m];
    } else {
      if (k > 0) prev = path[k - 1];
      if (k + 1 < m) next = path[k + 1];
    }
    const Eigen::Vector3d t = (next - prev).normalized();
    const Eigen::Vector3d b = (binormal_hint - binormal_hint.dot(t) * t).normalized();
    const Eigen::Vector3d n = b.cross(t);  // (N, B, T) right-handed: N x B = T.
    const Eigen::Vector2d ab = semi_axes[std::min<size_t>(k, semi_axes.size() - 1)];
    for (int j = 0; j < seg; ++j) {
      const double th = 2.0 * kPi * j / seg;
      const double u = ab.x() * SuperPow(std::cos(th), options.exponent);
      const double v = ab.y() * SuperPow(std::sin(th), options.exponent);
      mesh.vertices.push_back((path[k] + u * n + v * b).cast<float>());
    }
  }
  auto ring = [seg](int k, int j) { return k * seg + (j % seg); };
  const int spans = closed ? m : m - 1;
  for (int k = 0; k < spans; ++k) {
    const int k1 = (k + 1) % m;
    for (int j = 0; j < seg; ++j) {
      // Sections run counter-clockwise about T, so (k,j) (k,j+1) (k+1,j+1) faces outwards.
      mesh.triangles.emplace_back(ring(k, j), ring(k, j + 1), ring(k1, j + 1));
      mesh.triangles.emplace_back(ring(k, j), ring(k1, j + 1), ring(k1, j));
    }
  }
  if (!closed) {
    const int c0 = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(path.front().cast<float>());
    const int c1 = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(path.back().cast<float>());
    for (int j = 0; j < seg; ++j) {
      mesh.triangles.emplace_back(c0, ring(0, j + 1), ring(0, j));
      mesh.triangles.emplace_back(ring(m - 1, j), ring(m - 1, j + 1), c1);
    }
  }
  // Guard against a left-handed section parameterisation (never expected, cheap to check).
  if (geometry::SignedVolume(mesh) < 0.0) geometry::FlipWinding(&mesh);
  return mesh;
}

std::vector<Eigen::Vector3d> CubicBezier(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                         const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
                                         int n) {
  n = std::max(n, 1);
  std::vector<Eigen::Vector3d> out;
  out.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n, r = 1.0 - s;
    out.push_back(r * r * r * p0 + 3 * r * r * s * p1 + 3 * r * s * s * p2 + s * s * s * p3);
  }
  return out;
}

std::vector<Eigen::Vector3d> Segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n) {
  n = std::max(n, 1);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return out;
}

void AppendPath(std::vector<Eigen::Vector3d>* path, const std::vector<Eigen::Vector3d>& tail) {
  for (size_t i = 0; i < tail.size(); ++i) {
    if (i == 0 && !path->empty() && (path->back() - tail[0]).norm() < 1e-9) continue;
    path->push_back(tail[i]);
  }
}

std::vector<Eigen::Vector2d> RampSections(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                          int count) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < count; ++i) {
    const double s = count > 1 ? static_cast<double>(i) / (count - 1) : 0.0;
    out.push_back(a + (b - a) * s);
  }
  return out;
}

std::vector<Eigen::Vector2f> ToFloat(const std::vector<Eigen::Vector2d>& points) {
  std::vector<Eigen::Vector2f> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(p.cast<float>());
  return out;
}

}  // namespace negrasp::objects::internal
