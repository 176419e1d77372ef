#include "common/hand/scene_export.h"

#include <cmath>
#include <map>

#include "absl/strings/str_cat.h"
#include "common/status/status_macros.h"

namespace negrasp::hand {
namespace {

const scene::Rgba kUnlabelled = {0.67f, 0.71f, 0.78f, 1.f};

// Part colours, none of them red (red is reserved for forbidden parts).
scene::Rgba PartColour(int label) {
  static const scene::Rgba kPalette[] = {
      {0.12f, 0.47f, 0.71f, 1.f}, {0.17f, 0.63f, 0.17f, 1.f}, {1.00f, 0.73f, 0.16f, 1.f},
      {0.58f, 0.40f, 0.74f, 1.f}, {0.09f, 0.75f, 0.81f, 1.f}, {0.55f, 0.34f, 0.29f, 1.f},
      {0.74f, 0.74f, 0.13f, 1.f}, {0.89f, 0.47f, 0.76f, 1.f}, {0.35f, 0.35f, 0.78f, 1.f}};
  constexpr int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((label % n) + n) % n];
}

std::string PartName(int label, const std::vector<std::string>& names) {
  if (label < 0) return "object";
  const std::string name =
      label < static_cast<int>(names.size()) ? names[label] : absl::StrCat("part ", label);
  return absl::StrCat("object/", name);
}

// Appends one mesh per label (faces of that label, vertices renumbered).
void AppendParts(const geometry::TriangleMesh& object, const std::vector<int>& face_labels,
                 const std::vector<std::string>& names, const absl::flat_hash_set<int>& forbidden,
                 scene::Scene* out) {
  std::map<int, scene::SceneMesh> parts;  // by label, so the order is stable
  std::map<int, std::vector<int>> renumber;
  for (size_t f = 0; f < object.triangles.size(); ++f) {
    const int label = face_labels.empty() ? -1 : face_labels[f];
    auto [it, added] = parts.try_emplace(label);
    scene::SceneMesh& part = it->second;
    std::vector<int>& index = renumber[label];
    if (added) {
      const bool is_forbidden = forbidden.contains(label);
      part.name = PartName(label, names) + (is_forbidden ? " (F)" : "");
      part.colour = is_forbidden ? kForbiddenColour : label < 0 ? kUnlabelled : PartColour(label);
      index.assign(object.vertices.size(), -1);
    }
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      int& v = index[object.triangles[f][k]];
      if (v < 0) {
        v = static_cast<int>(part.mesh.vertices.size());
        part.mesh.vertices.push_back(object.vertices[object.triangles[f][k]]);
      }
      t[k] = v;
    }
    part.mesh.triangles.push_back(t);
  }
  for (auto& [label, part] : parts) out->meshes.push_back(std::move(part));
}

absl::Status CheckPose(const double* pose, const std::string& what) {
  for (int i = 0; pose != nullptr && i < kPoseDim; ++i) {
    if (!std::isfinite(pose[i])) {
      return absl::InvalidArgumentError(absl::StrCat(what, " pose[", i, "] is not finite"));
    }
  }
  return absl::OkStatus();
}

absl::Status AppendHands(const double* chosen, const std::vector<Pose>& particles,
                         const SceneExportOptions& options, scene::Scene* out) {
  RETURN_IF_ERROR(CheckPose(chosen, "hand"));
  for (size_t i = 0; i < particles.size(); ++i) {
    RETURN_IF_ERROR(CheckPose(particles[i].data(), absl::StrCat("particle ", i)));
  }
  const ShadowHandModel& hand = ShadowHandModel::Default();
  if (chosen != nullptr) {
    out->meshes.push_back({"hand", hand.PosedMesh(chosen, options.hand_segments), kHandColour});
  }
  for (size_t i = 0; i < particles.size(); ++i) {
    scene::Rgba colour = kHandColour;
    colour[3] = options.particle_alpha;
    out->meshes.push_back({absl::StrCat("particle ", i),
                           hand.PosedMesh(particles[i].data(), options.hand_segments), colour});
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<scene::Scene> MakeGraspScene(const geometry::TriangleMesh& object,
                                            const absl::flat_hash_set<int>& forbidden_labels,
                                            const double* chosen,
                                            const std::vector<Pose>& particles,
                                            const SceneExportOptions& options) {
  RETURN_IF_ERROR(geometry::ValidateMesh(object));
  scene::Scene out;
  AppendParts(object, object.face_labels, object.part_names, forbidden_labels, &out);
  RETURN_IF_ERROR(AppendHands(chosen, particles, options, &out));
  return out;
}

absl::StatusOr<scene::Scene> MakeGraspScene(const geometry::PointCloud& object,
                                            const absl::flat_hash_set<int>& forbidden_labels,
                                            const double* chosen,
                                            const std::vector<Pose>& particles,
                                            const SceneExportOptions& options) {
  RETURN_IF_ERROR(geometry::ValidatePointCloud(object));
  // A regular tetrahedron of edge ~ marker_size_m around each point, labelled like the point.
  geometry::TriangleMesh markers;
  std::vector<int> labels;
  const float s = static_cast<float>(options.marker_size_m) / (2.f * std::sqrt(2.f));
  const Eigen::Vector3f corners[4] = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};
  const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  for (size_t i = 0; i < object.points.size(); ++i) {
    const int base = static_cast<int>(markers.vertices.size());
    for (const auto& corner : corners) markers.vertices.push_back(object.points[i] + corner);
    for (const auto& f : faces) {
      markers.triangles.emplace_back(base + f[0], base + f[1], base + f[2]);
      labels.push_back(object.has_labels() ? object.labels[i] : -1);
    }
  }
  scene::Scene out;
  AppendParts(markers, labels, object.part_names, forbidden_labels, &out);
  RETURN_IF_ERROR(AppendHands(chosen, particles, options, &out));
  return out;
}

}  // namespace negrasp::hand
