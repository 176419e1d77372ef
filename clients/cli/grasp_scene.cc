#include "clients/cli/grasp_scene.h"

#include <algorithm>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/convert/convert.h"
#include "common/hand/scene_export.h"
#include "common/objects/objects.h"
#include "common/status/status_macros.h"

namespace negrasp::cli {
namespace {

absl::StatusOr<hand::Pose> PoseOf(const v1::HandPose& pose, const std::string& what) {
  if (pose.translation_size() != 3 || pose.axis_angle_size() != 3 ||
      pose.joints_size() != hand::kNumJoints) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": pose needs 3 + 3 + ", hand::kNumJoints, " values"));
  }
  const auto values = convert::PoseFromProto(pose);
  hand::Pose out;
  std::copy(values.begin(), values.end(), out.begin());
  return out;
}

// Labels of the parts the parser forbade, by name in `part_names`.
absl::flat_hash_set<int> ForbiddenLabels(const v1::ParseResponse& parse,
                                         const std::vector<std::string>& part_names,
                                         std::vector<std::string>* found) {
  absl::flat_hash_set<int> labels;
  for (const v1::PartEntry& part : parse.parts()) {
    if (!part.forbidden()) continue;
    const auto it = std::find(part_names.begin(), part_names.end(), part.name());
    if (it == part_names.end()) continue;
    labels.insert(static_cast<int>(it - part_names.begin()));
    found->push_back(part.name());
  }
  return labels;
}

// Occupied look-ahead slots (occupancy > 0.5) of one recorded step, metres.
std::vector<Eigen::Vector3f> LookaheadPoints(const v1::LookaheadTrajectories& lookahead, int step) {
  constexpr int kSlots = 8, kSlotValues = 4;  // sampler.proto, LookaheadTrajectories.contacts
  std::vector<Eigen::Vector3f> points;
  const int per_step = lookahead.num_particles() * kSlots * kSlotValues;
  for (int at = step * per_step; at < (step + 1) * per_step; at += kSlotValues) {
    if (lookahead.contacts(at + 3) > 0.5f) {
      points.emplace_back(lookahead.contacts(at), lookahead.contacts(at + 1),
                          lookahead.contacts(at + 2));
    }
  }
  return points;
}

// One marker mesh per recorded step, "lookahead/step i", from lavender (t = 0) to dark purple
// (t = 1), neither a part's colour nor red: a viewer plays the steps by showing one at a time.
absl::Status AppendLookahead(const v1::LookaheadTrajectories& lookahead, scene::Scene* out) {
  if (lookahead.num_steps() <= 0) return absl::OkStatus();
  const int64_t expected = int64_t{lookahead.num_steps()} * lookahead.num_particles() * 8 * 4;
  if (lookahead.num_particles() <= 0 || lookahead.contacts_size() != expected) {
    return absl::InvalidArgumentError(
        absl::StrCat("response.sample.lookahead: ", lookahead.contacts_size(),
                     " contact values for ", lookahead.num_steps(), " steps x ",
                     lookahead.num_particles(), " particles (expected ", expected, ")"));
  }
  hand::SceneExportOptions markers;
  markers.marker_size_m = kLookaheadMarker_m;
  for (int i = 0; i < lookahead.num_steps(); ++i) {
    geometry::PointCloud cloud;
    cloud.points = LookaheadPoints(lookahead, i);
    if (cloud.points.empty()) continue;
    ASSIGN_OR_RETURN(scene::Scene step, hand::MakeGraspScene(cloud, {}, nullptr, {}, markers));
    const float u =
        lookahead.num_steps() > 1 ? static_cast<float>(i) / (lookahead.num_steps() - 1) : 1.f;
    out->meshes.push_back({absl::StrCat(kLookaheadMeshPrefix, i),
                           std::move(step.meshes[0].mesh),
                           {0.8f - 0.4f * u, 0.65f - 0.55f * u, 0.95f - 0.35f * u, 1.f}});
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<GraspScene> GraspSceneOf(const v1::GraspRequest& request,
                                        const v1::GraspResponse& response, bool particles,
                                        const geometry::TriangleMesh* object_file) {
  ASSIGN_OR_RETURN(const hand::Pose chosen, PoseOf(response.pose(), "response"));
  std::vector<hand::Pose> others;
  if (particles) {
    for (int i = 0; i < response.sample().particles_size(); ++i) {
      ASSIGN_OR_RETURN(hand::Pose p,
                       PoseOf(response.sample().particles(i).pose(), absl::StrCat("particle ", i)));
      others.push_back(p);
    }
  }
  const v1::ObjectModel& object = request.object();
  std::vector<std::string> forbidden;
  absl::StatusOr<scene::Scene> scene;
  if (object_file != nullptr && !object_file->triangles.empty()) {
    const absl::flat_hash_set<int> labels =
        ForbiddenLabels(response.parse(), object_file->part_names, &forbidden);
    scene = hand::MakeGraspScene(*object_file, labels, chosen.data(), others);
  } else if (object.mesh().triangles_size() > 0) {
    // The contract's Mesh has no face labels: one colour, no F.
    scene = hand::MakeGraspScene(convert::MeshFromProto(object.mesh()), {}, chosen.data(), others);
  } else if (object.points().xyz_size() > 0) {
    geometry::PointCloud cloud = convert::CloudFromProto(object.points());
    cloud.labels.assign(object.point_labels().begin(), object.point_labels().end());
    cloud.part_names.assign(object.part_names().begin(), object.part_names().end());
    if (cloud.labels.size() != cloud.points.size()) cloud.labels.clear();
    const absl::flat_hash_set<int> labels =
        ForbiddenLabels(response.parse(), cloud.part_names, &forbidden);
    scene = hand::MakeGraspScene(cloud, labels, chosen.data(), others);
  } else {
    absl::StatusOr<objects::ObjectInstance> example =
        objects::MakeObject(object.category(), request.example_seed());
    if (!example.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("scene: the request has no mesh or points and '", object.category(),
                       "' is not a built-in category: ", example.status().message()));
    }
    const absl::flat_hash_set<int> labels =
        ForbiddenLabels(response.parse(), example->part_names, &forbidden);
    scene = hand::MakeGraspScene(example->mesh, labels, chosen.data(), others);
  }
  if (!scene.ok()) return scene.status();
  RETURN_IF_ERROR(AppendLookahead(response.sample().lookahead(), &*scene));
  GraspScene out{*std::move(scene), ""};
  out.note = forbidden.empty()
                 ? "no F drawn (the object has no labelled part the parser forbade)"
                 : absl::StrCat("F drawn as object part ", absl::StrJoin(forbidden, ", "));
  absl::StrAppend(&out.note, "; the grounding's F: ", response.forbidden_points(), " points");
  return out;
}

}  // namespace negrasp::cli
