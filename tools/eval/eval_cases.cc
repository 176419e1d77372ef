#include "tools/eval/eval_cases.h"

#include <cmath>
#include <fstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "common/convert/convert.h"
#include "common/hand/pose_layout.h"
#include "common/objects/objects.h"
#include "common/scores/contact_threshold.h"
#include "nlohmann/json.hpp"

namespace negrasp::eval {

std::vector<EvalCase> TestCases(const dataset::Dataset& data, int limit, dataset::Split split) {
  std::vector<EvalCase> all;
  for (int i = 0; i < static_cast<int>(data.neggrasp.size()); ++i) {
    const dataset::InstructionRecord& r = data.neggrasp[i];
    const int o = data.ObjectIndex(r.object_id);
    if (o < 0 || data.objects[o].split != split) continue;
    if (r.grasp_index < 0 || r.grasp_index >= static_cast<int>(data.grasps.size())) continue;
    const dataset::ObjectRecord& object = data.objects[o];
    EvalCase c;
    c.id = i;
    c.object = o;
    c.category = object.category;
    c.forbidden_part = r.forbidden_part;
    c.instruction = r.text;
    for (int p = 0; p < static_cast<int>(object.part_names.size()); ++p) {
      if (object.part_names[p] == r.forbidden_part) c.forbidden_label = p;
    }
    if (c.forbidden_label < 0) continue;
    for (int p : data.grasps[r.grasp_index].touched_parts) {
      if (p != c.forbidden_label) c.target_labels.push_back(p);
    }
    all.push_back(std::move(c));
  }
  if (limit <= 0 || static_cast<int>(all.size()) <= limit) return all;
  std::vector<EvalCase> spread;
  const double step = static_cast<double>(all.size()) / limit;
  for (int k = 0; k < limit; ++k) spread.push_back(all[static_cast<size_t>(k * step)]);
  return spread;
}

absl::StatusOr<v1::ObjectModel> ObjectForCase(const dataset::Dataset& data, const EvalCase& c) {
  const dataset::ObjectRecord& object = data.objects[c.object];
  v1::ObjectModel out;
  out.set_id(object.id);
  out.set_category(object.category);
  for (const auto& p : object.points) {
    for (float x : p) out.mutable_points()->add_xyz(x);
  }
  // The outward normals let the sampler's refinement tell inside from outside.
  if (object.normals.size() == object.points.size()) {
    for (const auto& n : object.normals) {
      for (float x : n) out.mutable_points()->add_normals(x);
    }
  }
  // "mug_0007" -> instance 7 of the dataset's seed; keep the mesh only if it is the same object.
  const size_t underscore = object.id.rfind('_');
  int index = -1;
  if (underscore != std::string::npos &&
      absl::SimpleAtoi(object.id.substr(underscore + 1), &index)) {
    auto instance = objects::MakeInstance(object.category, index, data.manifest.seed);
    if (instance.ok() && instance->id == object.id) {
      const geometry::Aabb box = geometry::BoundingBox(instance->mesh);
      bool inside = true;
      for (const auto& p : object.points) {
        for (int k = 0; k < 3 && inside; ++k) {
          inside = p[k] >= box.min[k] - 1e-3f && p[k] <= box.max[k] + 1e-3f;
        }
      }
      if (inside) convert::MeshToProto(instance->mesh, out.mutable_mesh());
    }
  }
  return out;
}

Prediction FromResponse(int case_id, const v1::GraspResponse& response, int code,
                        const std::string& error, double latency_s) {
  Prediction p;
  p.case_id = case_id;
  p.code = code;
  p.error = error;
  p.latency_s = latency_s;
  if (code != 0) return p;
  const auto& pose = response.pose();
  p.pose.insert(p.pose.end(), pose.translation().begin(), pose.translation().end());
  p.pose.insert(p.pose.end(), pose.axis_angle().begin(), pose.axis_angle().end());
  p.pose.insert(p.pose.end(), pose.joints().begin(), pose.joints().end());
  p.no_region = response.no_region();
  p.parsed_forbidden = response.parse().forbidden_part();
  p.forbidden_points = response.forbidden_points();
  if (response.physics().state() == v1::PHYSICS_STATE_VALIDATED) {
    p.stable = response.physics().result().stable();
    p.physics_penetration_m = response.physics().result().max_penetration_m();
  }
  p.physics_tries = response.physics_candidates_tried();
  for (const auto& st : response.stages()) {
    if (st.stage() == v1::STAGE_SAMPLE) p.sample_s = st.duration_s();
  }
  const auto& d = response.sample().diagnostics();
  p.unique_particles.assign(d.unique_particles().begin(), d.unique_particles().end());
  p.firing_rate.assign(d.guidance_firing_rate().begin(), d.guidance_firing_rate().end());
  p.refine_s = d.timings().refine_s();
  p.model = response.sample().model();
  const auto& particles = response.sample().particles();
  if (!particles.empty()) {
    int near_f = 0;
    for (const auto& q : particles) near_f += q.clearance_m() < scores::kContactThresholdM;
    p.particle_viol = static_cast<float>(near_f) / particles.size();
    double spread = 0;
    for (int axis = 0; axis < 3; ++axis) {
      double mean = 0, sq = 0;
      for (const auto& q : particles) mean += q.pose().translation(axis);
      mean /= particles.size();
      for (const auto& q : particles) {
        sq += (q.pose().translation(axis) - mean) * (q.pose().translation(axis) - mean);
      }
      spread += std::sqrt(sq / particles.size());
    }
    p.particle_spread_m = static_cast<float>(spread / 3);
  }
  return p;
}

absl::Status WritePredictions(const std::string& path, const std::vector<Prediction>& rows) {
  std::ofstream out(path);
  if (!out) return absl::UnavailableError(absl::StrCat("cannot write ", path));
  for (const Prediction& p : rows) {
    nlohmann::json j = {{"case", p.case_id},
                        {"code", p.code},
                        {"error", p.error},
                        {"pose", p.pose},
                        {"no_region", p.no_region},
                        {"parsed_forbidden", p.parsed_forbidden},
                        {"forbidden_points", p.forbidden_points},
                        {"stable", p.stable},
                        {"latency_s", p.latency_s},
                        {"sample_s", p.sample_s},
                        {"unique_particles", p.unique_particles},
                        {"firing_rate", p.firing_rate},
                        {"physics_penetration_m", p.physics_penetration_m},
                        {"physics_tries", p.physics_tries},
                        {"refine_s", p.refine_s},
                        {"particle_viol", p.particle_viol},
                        {"particle_spread_m", p.particle_spread_m},
                        {"model", p.model}};
    out << j.dump() << "\n";
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<Prediction>> ReadPredictions(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("no predictions at ", path));
  std::vector<Prediction> rows;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded() || !j.is_object()) {
      return absl::DataLossError(absl::StrCat(path, ":", line_no, ": not a JSON object"));
    }
    Prediction p;
    p.case_id = j.value("case", -1);
    p.code = j.value("code", 2);
    p.error = j.value("error", "");
    p.pose = j.value("pose", std::vector<float>{});
    p.no_region = j.value("no_region", false);
    p.parsed_forbidden = j.value("parsed_forbidden", "");
    p.forbidden_points = j.value("forbidden_points", 0);
    p.stable = j.value("stable", -1);
    p.latency_s = j.value("latency_s", 0.0);
    p.sample_s = j.value("sample_s", 0.0);
    p.unique_particles = j.value("unique_particles", std::vector<int>{});
    p.firing_rate = j.value("firing_rate", std::vector<float>{});
    p.physics_penetration_m = j.value("physics_penetration_m", -1.0f);
    p.physics_tries = j.value("physics_tries", 0);
    p.refine_s = j.value("refine_s", 0.0);
    p.model = j.value("model", "");
    p.particle_viol = j.value("particle_viol", -1.0f);
    p.particle_spread_m = j.value("particle_spread_m", -1.0f);
    if (p.code == 0 && p.pose.size() != hand::kPoseDim) {
      return absl::DataLossError(absl::StrCat(path, ":", line_no, ": pose has ", p.pose.size(),
                                              " values, expected ", hand::kPoseDim));
    }
    rows.push_back(std::move(p));
  }
  return rows;
}

std::vector<int> CaseIds(const std::vector<EvalCase>& cases) {
  std::vector<int> ids;
  ids.reserve(cases.size());
  for (const EvalCase& c : cases) ids.push_back(c.id);
  return ids;
}

}  // namespace negrasp::eval
