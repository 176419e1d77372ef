#include "common/geometry/primitives.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace negrasp::geometry {
namespace {

constexpr float kPi = 3.14159265358979323846f;

// Builds a closed tube from rings of equal size: ring i, vertex j (j wraps). Consecutive rings are
// joined by quads; with wrap_rings the last ring joins the first (torus), otherwise the ends are
// closed by fans to the cap centres. Winding is fixed afterwards by the sign of the volume.
TriangleMesh BuildRingMesh(const std::vector<std::vector<Eigen::Vector3f>>& rings, bool wrap_rings,
                           const std::optional<Eigen::Vector3f>& start_cap,
                           const std::optional<Eigen::Vector3f>& end_cap) {
  TriangleMesh mesh;
  const int n = static_cast<int>(rings.size());
  if (n == 0) return mesh;
  const int m = static_cast<int>(rings[0].size());
  for (const auto& ring : rings) {
    mesh.vertices.insert(mesh.vertices.end(), ring.begin(), ring.end());
  }
  auto id = [m](int i, int j) { return i * m + (j % m); };
  const int ring_pairs = wrap_rings ? n : n - 1;
  for (int i = 0; i < ring_pairs; ++i) {
    const int i1 = (i + 1) % n;
    for (int j = 0; j < m; ++j) {
      mesh.triangles.emplace_back(id(i, j), id(i1, j), id(i1, j + 1));
      mesh.triangles.emplace_back(id(i, j), id(i1, j + 1), id(i, j + 1));
    }
  }
  if (!wrap_rings) {
    if (start_cap) {
      const int c = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(*start_cap);
      for (int j = 0; j < m; ++j) mesh.triangles.emplace_back(c, id(0, j), id(0, j + 1));
    }
    if (end_cap) {
      const int c = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(*end_cap);
      for (int j = 0; j < m; ++j) mesh.triangles.emplace_back(c, id(n - 1, j + 1), id(n - 1, j));
    }
  }
  if (SignedVolume(mesh) < 0.0) FlipWinding(&mesh);
  return mesh;
}

TriangleMesh Finish(TriangleMesh mesh, const Eigen::Affine3f& transform) {
  Transform(&mesh, transform);
  return mesh;
}

std::vector<Eigen::Vector3f> Circle(float radius, float z, int segments) {
  std::vector<Eigen::Vector3f> ring(segments);
  for (int j = 0; j < segments; ++j) {
    const float a = 2.f * kPi * static_cast<float>(j) / static_cast<float>(segments);
    ring[j] = Eigen::Vector3f(radius * std::cos(a), radius * std::sin(a), z);
  }
  return ring;
}

double SignedArea2(const std::vector<Eigen::Vector2f>& poly) {
  double a = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2f& p = poly[i];
    const Eigen::Vector2f& q = poly[(i + 1) % poly.size()];
    a += static_cast<double>(p.x()) * q.y() - static_cast<double>(q.x()) * p.y();
  }
  return a;
}

double Cross2(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c) {
  return static_cast<double>(b.x() - a.x()) * (c.y() - a.y()) -
         static_cast<double>(b.y() - a.y()) * (c.x() - a.x());
}

// Ear clipping of a simple counter-clockwise polygon; returns index triples.
std::vector<Eigen::Vector3i> Triangulate(const std::vector<Eigen::Vector2f>& poly) {
  std::vector<int> idx(poly.size());
  for (size_t i = 0; i < poly.size(); ++i) idx[i] = static_cast<int>(i);
  std::vector<Eigen::Vector3i> tris;
  int guard = 0;
  while (idx.size() > 3 && guard < 10000) {
    ++guard;
    bool clipped = false;
    const int k = static_cast<int>(idx.size());
    for (int i = 0; i < k; ++i) {
      const int a = idx[(i + k - 1) % k], b = idx[i], c = idx[(i + 1) % k];
      if (Cross2(poly[a], poly[b], poly[c]) <= 0.0) continue;  // reflex or flat
      bool contains = false;
      for (int j = 0; j < k && !contains; ++j) {
        const int p = idx[j];
        if (p == a || p == b || p == c) continue;
        contains = Cross2(poly[a], poly[b], poly[p]) >= 0.0 &&
                   Cross2(poly[b], poly[c], poly[p]) >= 0.0 &&
                   Cross2(poly[c], poly[a], poly[p]) >= 0.0;
      }
      if (contains) continue;
      tris.emplace_back(a, b, c);
      idx.erase(idx.begin() + i);
      clipped = true;
      break;
    }
    if (!clipped) {  // numerically stuck (near-degenerate input): clip any vertex
      tris.emplace_back(idx[k - 1], idx[0], idx[1]);
      idx.erase(idx.begin());
    }
  }
  if (idx.size() == 3) tris.emplace_back(idx[0], idx[1], idx[2]);
  return tris;
}

}  // namespace

TriangleMesh MakeRevolution(const std::vector<Eigen::Vector2f>& profile_rz, int segments,
                            const Eigen::Affine3f& transform) {
  segments = std::max(segments, 3);
  std::vector<Eigen::Vector2f> profile = profile_rz;
  TriangleMesh empty;
  if (profile.empty()) return empty;
  // Leading / trailing points on the axis are poles: they become the cap centres.
  std::optional<Eigen::Vector3f> start_cap, end_cap;
  size_t first = 0, last = profile.size();
  while (first < last && profile[first].x() <= 0.f) ++first;
  while (last > first && profile[last - 1].x() <= 0.f) --last;
  if (first == last) return empty;
  start_cap = Eigen::Vector3f(0.f, 0.f, profile[first > 0 ? first - 1 : first].y());
  end_cap = Eigen::Vector3f(0.f, 0.f, profile[last < profile.size() ? last : last - 1].y());
  std::vector<std::vector<Eigen::Vector3f>> rings;
  for (size_t i = first; i < last; ++i)
    rings.push_back(Circle(profile[i].x(), profile[i].y(), segments));
  return Finish(BuildRingMesh(rings, false, start_cap, end_cap), transform);
}

TriangleMesh MakeCylinder(float radius, float height, int segments,
                          const Eigen::Affine3f& transform) {
  return MakeRevolution({{radius, -0.5f * height}, {radius, 0.5f * height}}, segments, transform);
}

TriangleMesh MakeFrustum(float bottom_radius, float top_radius, float height, int segments,
                         const Eigen::Affine3f& transform) {
  const float h = 0.5f * height;
  if (bottom_radius <= 0.f) {
    // Cone apex at the bottom: one ring at the top, pole at the bottom.
    return MakeRevolution({{0.f, -h}, {top_radius, h}}, segments, transform);
  }
  if (top_radius <= 0.f)
    return MakeRevolution({{bottom_radius, -h}, {0.f, h}}, segments, transform);
  return MakeRevolution({{bottom_radius, -h}, {top_radius, h}}, segments, transform);
}

TriangleMesh MakeBox(const Eigen::Vector3f& h, const Eigen::Affine3f& transform) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                               (i & 4) ? h.z() : -h.z());
  }
  // Two triangles per face, outward (counter-clockwise seen from outside).
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.emplace_back(f[0], f[1], f[2]);
    mesh.triangles.emplace_back(f[0], f[2], f[3]);
  }
  if (SignedVolume(mesh) < 0.0) FlipWinding(&mesh);
  return Finish(std::move(mesh), transform);
}

TriangleMesh MakeEllipsoid(const Eigen::Vector3f& radii, int rings, int segments,
                           const Eigen::Affine3f& transform) {
  rings = std::max(rings, 2);
  std::vector<Eigen::Vector2f> profile;
  for (int k = 0; k <= rings; ++k) {
    const float t = kPi * static_cast<float>(k) / static_cast<float>(rings);
    profile.emplace_back(k == 0 || k == rings ? 0.f : std::sin(t), -std::cos(t));
  }
  const Eigen::Affine3f scale(Eigen::Scaling(radii));
  return MakeRevolution(profile, segments, transform * scale);
}

TriangleMesh MakeSphere(float radius, int rings, int segments, const Eigen::Affine3f& transform) {
  return MakeEllipsoid(Eigen::Vector3f::Constant(radius), rings, segments, transform);
}

TriangleMesh MakeCapsule(float radius, float length, int rings, int segments,
                         const Eigen::Affine3f& transform) {
  rings = std::max(rings, 2);
  const float h = 0.5f * std::max(length, 0.f);
  std::vector<Eigen::Vector2f> profile;
  for (int k = 0; k <= rings; ++k) {  // bottom hemisphere, pole to equator
    const float t = 0.5f * kPi * static_cast<float>(k) / static_cast<float>(rings);
    profile.emplace_back(k == 0 ? 0.f : radius * std::sin(t), -h - radius * std::cos(t));
  }
  for (int k = (h > 0.f ? 0 : 1); k <= rings; ++k) {  // top hemisphere, equator to pole
    const float t = 0.5f * kPi * static_cast<float>(k) / static_cast<float>(rings);
    profile.emplace_back(k == rings ? 0.f : radius * std::cos(t), h + radius * std::sin(t));
  }
  return MakeRevolution(profile, segments, transform);
}

TriangleMesh MakeTorus(float major, float minor, int major_segments, int minor_segments,
                       const Eigen::Affine3f& transform) {
  major_segments = std::max(major_segments, 3);
  minor_segments = std::max(minor_segments, 3);
  std::vector<std::vector<Eigen::Vector3f>> rings(major_segments);
  for (int i = 0; i < major_segments; ++i) {
    const float u = 2.f * kPi * static_cast<float>(i) / static_cast<float>(major_segments);
    for (int j = 0; j < minor_segments; ++j) {
      const float v = 2.f * kPi * static_cast<float>(j) / static_cast<float>(minor_segments);
      const float rr = major + minor * std::cos(v);
      rings[i].emplace_back(rr * std::cos(u), rr * std::sin(u), minor * std::sin(v));
    }
  }
  return Finish(BuildRingMesh(rings, true, std::nullopt, std::nullopt), transform);
}

TriangleMesh MakeTorusSegment(float major, float minor, float begin, float end, int major_segments,
                              int minor_segments, const Eigen::Affine3f& transform) {
  major_segments = std::max(major_segments, 1);
  minor_segments = std::max(minor_segments, 3);
  std::vector<std::vector<Eigen::Vector3f>> rings(major_segments + 1);
  for (int i = 0; i <= major_segments; ++i) {
    const float u =
        begin + (end - begin) * static_cast<float>(i) / static_cast<float>(major_segments);
    for (int j = 0; j < minor_segments; ++j) {
      const float v = 2.f * kPi * static_cast<float>(j) / static_cast<float>(minor_segments);
      const float rr = major + minor * std::cos(v);
      rings[i].emplace_back(rr * std::cos(u), rr * std::sin(u), minor * std::sin(v));
    }
  }
  const Eigen::Vector3f c0(major * std::cos(begin), major * std::sin(begin), 0.f);
  const Eigen::Vector3f c1(major * std::cos(end), major * std::sin(end), 0.f);
  return Finish(BuildRingMesh(rings, false, c0, c1), transform);
}

TriangleMesh MakeTube(const std::vector<Eigen::Vector3f>& path, float radius, int segments,
                      const Eigen::Affine3f& transform) {
  segments = std::max(segments, 3);
  const int n = static_cast<int>(path.size());
  if (n < 2) return TriangleMesh();
  std::vector<Eigen::Vector3f> tangents(n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3f t = Eigen::Vector3f::Zero();
    if (i > 0) t += (path[i] - path[i - 1]).normalized();
    if (i + 1 < n) t += (path[i + 1] - path[i]).normalized();
    if (t.squaredNorm() < 1e-12f) t = (path[std::min(i + 1, n - 1)] - path[std::max(i - 1, 0)]);
    tangents[i] = t.normalized();
  }
  // Initial normal: any unit vector perpendicular to the first tangent; then propagate by
  // projection onto each next normal plane (a discrete rotation-minimising frame).
  Eigen::Vector3f normal = tangents[0].unitOrthogonal();
  std::vector<std::vector<Eigen::Vector3f>> rings(n);
  for (int i = 0; i < n; ++i) {
    if (i > 0) {
      Eigen::Vector3f projected = normal - normal.dot(tangents[i]) * tangents[i];
      if (projected.squaredNorm() > 1e-12f)
        normal = projected.normalized();
      else
        normal = tangents[i].unitOrthogonal();
    }
    const Eigen::Vector3f binormal = tangents[i].cross(normal);
    for (int j = 0; j < segments; ++j) {
      const float a = 2.f * kPi * static_cast<float>(j) / static_cast<float>(segments);
      rings[i].push_back(path[i] + radius * (std::cos(a) * normal + std::sin(a) * binormal));
    }
  }
  return Finish(BuildRingMesh(rings, false, path.front(), path.back()), transform);
}

TriangleMesh MakeExtrudedPolygon(const std::vector<Eigen::Vector2f>& polygon, float thickness,
                                 const Eigen::Affine3f& transform) {
  TriangleMesh mesh;
  if (polygon.size() < 3) return mesh;
  std::vector<Eigen::Vector2f> poly = polygon;
  if (SignedArea2(poly) < 0.0) std::reverse(poly.begin(), poly.end());
  const int n = static_cast<int>(poly.size());
  const float h = 0.5f * thickness;
  for (const auto& p : poly) mesh.vertices.emplace_back(p.x(), p.y(), -h);
  for (const auto& p : poly) mesh.vertices.emplace_back(p.x(), p.y(), h);
  for (const Eigen::Vector3i& t : Triangulate(poly)) {
    mesh.triangles.emplace_back(t[0] + n, t[1] + n, t[2] + n);  // top, normal +z
    mesh.triangles.emplace_back(t[0], t[2], t[1]);              // bottom, normal -z
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.emplace_back(i, j, j + n);
    mesh.triangles.emplace_back(i, j + n, i + n);
  }
  if (SignedVolume(mesh) < 0.0) FlipWinding(&mesh);
  return Finish(std::move(mesh), transform);
}

}  // namespace negrasp::geometry
