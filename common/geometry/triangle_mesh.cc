#include "common/geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <unordered_map>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/str_cat.h"

namespace negrasp::geometry {
namespace {

bool Finite(const Eigen::Vector3f& v) { return v.allFinite(); }

absl::Status ValidateLabels(const std::vector<int>& labels, size_t expected,
                            const std::vector<std::string>& names, const char* what) {
  if (labels.empty()) return absl::OkStatus();
  if (labels.size() != expected) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, " labels: ", labels.size(), " labels for ", expected, " elements"));
  }
  if (names.empty()) return absl::OkStatus();
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < -1 || labels[i] >= static_cast<int>(names.size())) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, " label ", labels[i], " at ", i, " outside [-1, ", names.size(), ")"));
    }
  }
  return absl::OkStatus();
}

// Uniform double in [0, 1) from raw 64-bit draws: the same on every standard library (the
// std distributions are implementation-defined).
double Uniform01(std::mt19937_64& rng) { return (rng() >> 11) * (1.0 / 9007199254740992.0); }

}  // namespace

absl::Status ValidateMesh(const TriangleMesh& mesh) {
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!Finite(mesh.vertices[i])) {
      return absl::InvalidArgumentError(absl::StrCat("mesh vertex ", i, " is not finite"));
    }
  }
  const int n = static_cast<int>(mesh.vertices.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int idx = mesh.triangles[t][k];
      if (idx < 0 || idx >= n) {
        return absl::InvalidArgumentError(
            absl::StrCat("mesh triangle ", t, " index ", idx, " outside [0, ", n, ")"));
      }
    }
  }
  return ValidateLabels(mesh.face_labels, mesh.triangles.size(), mesh.part_names, "face");
}

absl::Status ValidatePointCloud(const PointCloud& cloud) {
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    if (!Finite(cloud.points[i])) {
      return absl::InvalidArgumentError(absl::StrCat("point ", i, " is not finite"));
    }
  }
  if (!cloud.normals.empty()) {
    if (cloud.normals.size() != cloud.points.size()) {
      return absl::InvalidArgumentError(
          absl::StrCat(cloud.normals.size(), " normals for ", cloud.points.size(), " points"));
    }
    for (size_t i = 0; i < cloud.normals.size(); ++i) {
      if (!Finite(cloud.normals[i])) {
        return absl::InvalidArgumentError(absl::StrCat("normal ", i, " is not finite"));
      }
    }
  }
  return ValidateLabels(cloud.labels, cloud.points.size(), cloud.part_names, "point");
}

Aabb BoundingBox(const std::vector<Eigen::Vector3f>& points) {
  Aabb box;
  if (points.empty()) return box;
  box.min = box.max = points[0];
  for (const auto& p : points) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}
Aabb BoundingBox(const TriangleMesh& mesh) { return BoundingBox(mesh.vertices); }
Aabb BoundingBox(const PointCloud& cloud) { return BoundingBox(cloud.points); }

double TriangleArea(const TriangleMesh& mesh, int t) {
  const Eigen::Vector3i& f = mesh.triangles[t];
  const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>();
  const Eigen::Vector3d b = mesh.vertices[f[1]].cast<double>();
  const Eigen::Vector3d c = mesh.vertices[f[2]].cast<double>();
  return 0.5 * (b - a).cross(c - a).norm();
}

double SurfaceArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) area += TriangleArea(mesh, t);
  return area;
}

Eigen::Vector3f FaceNormal(const TriangleMesh& mesh, int t) {
  const Eigen::Vector3i& f = mesh.triangles[t];
  const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>();
  const Eigen::Vector3d n =
      (mesh.vertices[f[1]].cast<double>() - a).cross(mesh.vertices[f[2]].cast<double>() - a);
  const double len = n.norm();
  if (!(len > 0.0)) return Eigen::Vector3f::Zero();
  return (n / len).cast<float>();
}

double SignedVolume(const TriangleMesh& mesh) {
  // Divergence theorem: V = sum over faces of a . (b x c) / 6, about the vertex centroid to keep
  // the sum well conditioned far from the origin.
  if (mesh.vertices.empty()) return 0.0;
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) o += v.cast<double>();
  o /= static_cast<double>(mesh.vertices.size());
  double six_v = 0.0;
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>() - o;
    const Eigen::Vector3d b = mesh.vertices[f[1]].cast<double>() - o;
    const Eigen::Vector3d c = mesh.vertices[f[2]].cast<double>() - o;
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

EdgeReport AnalyzeEdges(const TriangleMesh& mesh) {
  // Key: (min, max) vertex pair; value: count of uses and count of uses in the (min->max)
  // direction.
  struct Use {
    int total = 0;
    int forward = 0;
  };
  absl::flat_hash_map<uint64_t, Use> edges;
  edges.reserve(mesh.triangles.size() * 2);
  for (const auto& f : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = static_cast<uint32_t>(f[k]);
      const uint32_t b = static_cast<uint32_t>(f[(k + 1) % 3]);
      if (a == b) continue;  // degenerate edge
      const uint64_t key = (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      Use& use = edges[key];
      ++use.total;
      if (a < b) ++use.forward;
    }
  }
  EdgeReport report;
  report.num_edges = static_cast<int64_t>(edges.size());
  for (const auto& [key, use] : edges) {
    if (use.total == 1) ++report.boundary_edges;
    if (use.total > 2) ++report.nonmanifold_edges;
    if (use.forward > 1 || use.total - use.forward > 1) report.consistently_oriented = false;
  }
  return report;
}

bool IsWatertight(const TriangleMesh& mesh) {
  return !mesh.triangles.empty() && AnalyzeEdges(mesh).watertight();
}

void Translate(TriangleMesh* mesh, const Eigen::Vector3f& offset) {
  for (auto& v : mesh->vertices) v += offset;
}
void Scale(TriangleMesh* mesh, float factor) {
  for (auto& v : mesh->vertices) v *= factor;
  if (factor < 0.f) FlipWinding(mesh);
}
void Scale(TriangleMesh* mesh, const Eigen::Vector3f& factors) {
  for (auto& v : mesh->vertices) v = v.cwiseProduct(factors);
  if (factors.prod() < 0.f) FlipWinding(mesh);
}
void Transform(TriangleMesh* mesh, const Eigen::Affine3f& transform) {
  for (auto& v : mesh->vertices) v = transform * v;
  if (transform.linear().determinant() < 0.f) FlipWinding(mesh);
}
void Translate(PointCloud* cloud, const Eigen::Vector3f& offset) {
  for (auto& p : cloud->points) p += offset;
}
void Scale(PointCloud* cloud, float factor) {
  for (auto& p : cloud->points) p *= factor;
  if (factor < 0.f) {
    for (auto& n : cloud->normals) n = -n;
  }
}
void FlipWinding(TriangleMesh* mesh) {
  for (auto& f : mesh->triangles) std::swap(f[1], f[2]);
}

void SetAllFaceLabels(TriangleMesh* mesh, int label, const std::string& name) {
  mesh->face_labels.assign(mesh->triangles.size(), label);
  if (label < 0) return;
  if (static_cast<int>(mesh->part_names.size()) <= label) mesh->part_names.resize(label + 1);
  mesh->part_names[label] = name;
}

TriangleMesh MergeMeshes(absl::Span<const TriangleMesh> meshes) {
  TriangleMesh out;
  bool any_labels = false;
  size_t nv = 0, nt = 0;
  for (const auto& m : meshes) {
    any_labels = any_labels || m.has_labels();
    nv += m.vertices.size();
    nt += m.triangles.size();
  }
  out.vertices.reserve(nv);
  out.triangles.reserve(nt);
  std::map<std::string, int> name_to_label;
  for (const auto& m : meshes) {
    const int base = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (const auto& f : m.triangles) out.triangles.push_back(f + Eigen::Vector3i::Constant(base));
    if (!any_labels) continue;
    // Remap this mesh's labels to merged labels by name.
    std::vector<int> remap(m.part_names.size(), -1);
    for (size_t l = 0; l < m.part_names.size(); ++l) {
      const std::string& name = m.part_names[l];
      if (name.empty()) {
        remap[l] = static_cast<int>(l);
        if (out.part_names.size() <= l) out.part_names.resize(l + 1);
        continue;
      }
      auto it = name_to_label.find(name);
      if (it == name_to_label.end()) {
        int label = static_cast<int>(out.part_names.size());
        out.part_names.push_back(name);
        it = name_to_label.emplace(name, label).first;
      }
      remap[l] = it->second;
    }
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      int label = m.has_labels() ? m.face_labels[t] : -1;
      if (label >= 0 && label < static_cast<int>(remap.size())) label = remap[label];
      out.face_labels.push_back(label);
    }
  }
  // Labels without any name beyond the named ones keep their value; make part_names cover them
  // so that ValidateMesh passes.
  if (!out.part_names.empty()) {
    int max_label = -1;
    for (int l : out.face_labels) max_label = std::max(max_label, l);
    if (max_label >= static_cast<int>(out.part_names.size())) out.part_names.resize(max_label + 1);
  }
  return out;
}

void WeldVertices(TriangleMesh* mesh, float tolerance) {
  const double cell = std::max(static_cast<double>(tolerance), 1e-12);
  struct KeyHash {
    size_t operator()(const std::array<int64_t, 3>& k) const {
      return static_cast<size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<int64_t, 3>, int, KeyHash> grid;
  std::vector<int> remap(mesh->vertices.size());
  std::vector<Eigen::Vector3f> kept;
  const double tol2 = static_cast<double>(tolerance) * tolerance;
  for (size_t i = 0; i < mesh->vertices.size(); ++i) {
    const Eigen::Vector3f& v = mesh->vertices[i];
    const std::array<int64_t, 3> key = {static_cast<int64_t>(std::floor(v.x() / cell)),
                                        static_cast<int64_t>(std::floor(v.y() / cell)),
                                        static_cast<int64_t>(std::floor(v.z() / cell))};
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx) {
      for (int dy = -1; dy <= 1 && found < 0; ++dy) {
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it != grid.end() && (kept[it->second] - v).cast<double>().squaredNorm() <= tol2) {
            found = it->second;
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(kept.size());
      kept.push_back(v);
      grid.emplace(key, found);
    }
    remap[i] = found;
  }
  std::vector<Eigen::Vector3i> tris;
  std::vector<int> labels;
  for (size_t t = 0; t < mesh->triangles.size(); ++t) {
    const Eigen::Vector3i& f = mesh->triangles[t];
    const Eigen::Vector3i g(remap[f[0]], remap[f[1]], remap[f[2]]);
    if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) continue;
    tris.push_back(g);
    if (mesh->has_labels()) labels.push_back(mesh->face_labels[t]);
  }
  mesh->vertices = std::move(kept);
  mesh->triangles = std::move(tris);
  if (mesh->has_labels()) mesh->face_labels = std::move(labels);
}

PointCloud SampleSurface(const TriangleMesh& mesh, int count, uint64_t seed) {
  PointCloud cloud;
  cloud.part_names = mesh.part_names;
  const size_t nt = mesh.triangles.size();
  if (count <= 0 || nt == 0) return cloud;
  std::vector<double> cumulative(nt);
  double total = 0.0;
  for (size_t t = 0; t < nt; ++t) {
    total += TriangleArea(mesh, t);
    cumulative[t] = total;
  }
  if (!(total > 0.0)) return cloud;
  std::mt19937_64 rng(seed);
  cloud.points.reserve(count);
  cloud.normals.reserve(count);
  if (mesh.has_labels()) cloud.labels.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double pick = Uniform01(rng) * total;
    size_t t = std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin();
    if (t >= nt) t = nt - 1;
    // Uniform point in a triangle: sqrt trick (Osada et al. 2002).
    const double r1 = std::sqrt(Uniform01(rng));
    const double r2 = Uniform01(rng);
    const Eigen::Vector3i& f = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[f[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[f[2]].cast<double>();
    const Eigen::Vector3d p = (1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c;
    cloud.points.push_back(p.cast<float>());
    cloud.normals.push_back(FaceNormal(mesh, static_cast<int>(t)));
    if (mesh.has_labels()) cloud.labels.push_back(mesh.face_labels[t]);
  }
  return cloud;
}

}  // namespace negrasp::geometry
