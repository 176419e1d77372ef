#include "common/hand/scene_export.h"

#include <cmath>
#include <unordered_map>

#include "absl/strings/str_cat.h"
#include "common/geometry/mesh_io.h"
#include "common/hand/shadow_hand.h"
#include "common/status/status_macros.h"

namespace negrasp::hand {
namespace {

using Color = Eigen::Matrix<uint8_t, 3, 1>;

const Color kForbidden(220, 30, 30);
const Color kUnlabelled(170, 180, 200);
const Color kHand(150, 150, 150);

// Part colours, none of them red (red is reserved for forbidden parts).
Color PartColor(int label) {
  static const Color kPalette[] = {{31, 119, 180},  {44, 160, 44},   {255, 187, 40},
                                   {148, 103, 189}, {23, 190, 207},  {140, 86, 75},
                                   {188, 189, 34},  {227, 119, 194}, {90, 90, 200}};
  constexpr int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((label % n) + n) % n];
}

Color LabelColor(int label, const absl::flat_hash_set<int>& forbidden) {
  if (forbidden.contains(label)) return kForbidden;
  if (label < 0) return kUnlabelled;
  return PartColor(label);
}

// Appends `mesh` with per-face colours (vertices split per colour so every viewer shows them).
void AppendColoredByFace(const geometry::TriangleMesh& mesh, const std::vector<Color>& face_colors,
                         geometry::ColoredMesh* out) {
  std::unordered_map<int64_t, int> index;  // (vertex, colour key) -> output vertex
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Color& c = face_colors[t];
    const int64_t key_color = (int64_t{c[0]} << 16) | (int64_t{c[1]} << 8) | c[2];
    Eigen::Vector3i f;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[t][k];
      const int64_t key = (static_cast<int64_t>(v) << 24) | key_color;
      auto it = index.find(key);
      if (it == index.end()) {
        it = index.emplace(key, static_cast<int>(out->mesh.vertices.size())).first;
        out->mesh.vertices.push_back(mesh.vertices[v]);
        out->colors.push_back(c);
      }
      f[k] = it->second;
    }
    out->mesh.triangles.push_back(f);
  }
}

void AppendHand(const double* pose28, const SceneExportOptions& options,
                geometry::ColoredMesh* out) {
  if (pose28 == nullptr) return;
  const geometry::TriangleMesh hand =
      ShadowHandModel::Default().PosedMesh(pose28, options.hand_segments);
  AppendColoredByFace(hand, std::vector<Color>(hand.triangles.size(), kHand), out);
}

absl::Status CheckPose(const double* pose28) {
  if (pose28 == nullptr) return absl::OkStatus();
  for (int i = 0; i < kPoseDim; ++i) {
    if (!std::isfinite(pose28[i])) {
      return absl::InvalidArgumentError(absl::StrCat("WriteScenePly: pose[", i, "] is not finite"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status WriteScenePly(const std::string& path, const geometry::TriangleMesh& object,
                           const absl::flat_hash_set<int>& forbidden_labels, const double* pose28,
                           const SceneExportOptions& options) {
  RETURN_IF_ERROR(geometry::ValidateMesh(object));
  RETURN_IF_ERROR(CheckPose(pose28));
  geometry::ColoredMesh scene;
  std::vector<Color> colors(object.triangles.size());
  for (size_t t = 0; t < object.triangles.size(); ++t) {
    colors[t] = LabelColor(object.has_labels() ? object.face_labels[t] : -1, forbidden_labels);
  }
  AppendColoredByFace(object, colors, &scene);
  AppendHand(pose28, options, &scene);
  return geometry::WriteColoredMeshPly(path, scene);
}

absl::Status WriteScenePly(const std::string& path, const geometry::PointCloud& object,
                           const absl::flat_hash_set<int>& forbidden_labels, const double* pose28,
                           const SceneExportOptions& options) {
  RETURN_IF_ERROR(geometry::ValidatePointCloud(object));
  RETURN_IF_ERROR(CheckPose(pose28));
  geometry::ColoredMesh scene;
  // A regular tetrahedron of edge ~ marker_size_m around each point.
  const float s = static_cast<float>(options.marker_size_m) / (2.f * std::sqrt(2.f));
  const Eigen::Vector3f corners[4] = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};
  const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  for (size_t i = 0; i < object.points.size(); ++i) {
    const Color c = LabelColor(object.has_labels() ? object.labels[i] : -1, forbidden_labels);
    const int base = static_cast<int>(scene.mesh.vertices.size());
    for (const auto& corner : corners) {
      scene.mesh.vertices.push_back(object.points[i] + corner);
      scene.colors.push_back(c);
    }
    for (const auto& f : faces)
      scene.mesh.triangles.emplace_back(base + f[0], base + f[1], base + f[2]);
  }
  AppendHand(pose28, options, &scene);
  return geometry::WriteColoredMeshPly(path, scene);
}

}  // namespace negrasp::hand
