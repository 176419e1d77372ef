// negrasp-eval-generator: evaluates a trained generator alone (no steering) on the held-out
// (test-split) objects of a dataset:
//   * validation losses (grasp / coordinate / occupancy / link) and link accuracy;
//   * for 25-step Euler samples under each positive instruction: share whose hand (FK, collision
//     shapes) touches the object within 4 mm, share touching an instructed part, mean and
//     median penetration depth of object points inside the hand (DexGYS metric,
//     docs/reference.md, DexGYS metrics), and the distance of the predicted occupied contact
//     slots to the object;
//   * the same FK measures on the dataset's own grasps for the same instructions (reference).
//
//   negrasp-eval-generator --model=models/small --data=data/small --instructions=200
//
// Prints a human-readable table and, with --json, writes the figures to a file.

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <set>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "common/dataset/dataset.h"
#include "common/geometry/point_kdtree.h"
#include "common/hand/hand_object.h"
#include "common/hand/pose_layout.h"
#include "common/model/cpu_runtime.h"
#include "common/model/grasp_generator.h"
#include "common/scores/contact_threshold.h"
#include "tools/train/trainer.h"

ABSL_FLAG(std::string, model, "models/small", "checkpoint directory");
ABSL_FLAG(std::string, data, "data/small", "dataset directory");
ABSL_FLAG(int, instructions, 200, "test-split positive instructions to sample (0: all)");
ABSL_FLAG(int, samples, 4, "Euler samples per instruction");
ABSL_FLAG(int, steps, 25, "Euler steps");
ABSL_FLAG(int, val_batches, 8, "validation batches of 64");
ABSL_FLAG(int, threads, 2, "intra-op threads");
ABSL_FLAG(uint64_t, seed, 0, "sampling seed");
ABSL_FLAG(std::string, json, "", "also write the figures to this JSON file");

namespace {

using negrasp::dataset::Dataset;
namespace hand = negrasp::hand;

struct FkStats {
  int n = 0, contact = 0, on_part = 0;
  std::vector<double> penetration_m;
  void Add(const negrasp::geometry::PointKdTree& tree, const negrasp::dataset::ObjectRecord& obj,
           const std::set<int>& target_parts, const double* pose) {
    ++n;
    auto lc = hand::LinkContactsWithCloud(tree, pose, negrasp::scores::kContactThresholdM);
    if (lc.num_links_in_contact > 0) ++contact;
    bool part = false;
    for (int l = 0; l < hand::kNumLinks; ++l) {
      if (!lc.in_contact[l] || lc.nearest_point[l] < 0) continue;
      if (target_parts.count(obj.labels[lc.nearest_point[l]])) part = true;
    }
    if (part) ++on_part;
    penetration_m.push_back(hand::MaxObjectPointDepthInHand(tree, pose));
  }
  double Mean() const {
    double s = 0;
    for (double p : penetration_m) s += p;
    return penetration_m.empty() ? 0 : s / penetration_m.size();
  }
  double Median() const {
    if (penetration_m.empty()) return 0;
    auto v = penetration_m;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }
  nlohmann::json ToJson() const {
    return {{"count", n},
            {"share_in_contact", n ? double(contact) / n : 0},
            {"share_touching_instructed_part", n ? double(on_part) / n : 0},
            {"mean_penetration_m", Mean()},
            {"median_penetration_m", Median()}};
  }
};

int Fail(const absl::Status& s) {
  std::fprintf(stderr, "negrasp-eval-generator: %s\n", s.ToString().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  negrasp::model::ConfigureCpuRuntime(absl::GetFlag(FLAGS_threads));
  auto data = Dataset::Load(absl::GetFlag(FLAGS_data));
  if (!data.ok()) return Fail(data.status());
  auto gen = negrasp::model::GraspGenerator::Load(absl::GetFlag(FLAGS_model));
  if (!gen.ok()) return Fail(gen.status());
  auto* generator = gen->get();
  auto trainer = negrasp::train::Trainer::ForEvaluation(*data, std::move(gen).value());
  if (!trainer.ok()) return Fail(trainer.status());
  auto val = (*trainer)->Validate(absl::GetFlag(FLAGS_val_batches));
  if (!val.ok()) return Fail(val.status());

  // Instructions of held-out objects, spread evenly over the list.
  std::vector<const negrasp::dataset::InstructionRecord*> recs;
  for (const auto& r : data->positives) {
    const int o = data->ObjectIndex(r.object_id);
    if (o >= 0 && data->objects[o].split == negrasp::dataset::Split::kTest) recs.push_back(&r);
  }
  const int limit = absl::GetFlag(FLAGS_instructions);
  if (limit > 0 && static_cast<int>(recs.size()) > limit) {
    std::vector<const negrasp::dataset::InstructionRecord*> pick;
    for (int i = 0; i < limit; ++i) pick.push_back(recs[(i * recs.size()) / limit]);
    recs = pick;
  }
  FkStats sampled, reference;
  double contact_dist_sum = 0;
  int64_t contact_slots = 0, samples_without_contacts = 0;
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < recs.size(); ++i) {
    const auto& rec = *recs[i];
    const auto& obj = data->objects[data->ObjectIndex(rec.object_id)];
    std::vector<Eigen::Vector3f> pts;
    for (const auto& p : obj.points) pts.emplace_back(p[0], p[1], p[2]);
    negrasp::geometry::PointKdTree tree(pts);
    std::set<int> targets;
    for (const auto& name : rec.target_parts) {
      for (size_t k = 0; k < obj.part_names.size(); ++k) {
        if (obj.part_names[k] == name) targets.insert(static_cast<int>(k));
      }
    }
    auto points = torch::from_blob(const_cast<std::array<float, 3>*>(obj.points.data()),
                                   {static_cast<int64_t>(obj.points.size()), 3}, torch::kFloat);
    auto memory = generator->PrepareMemory(points, {rec.text});
    if (!memory.ok()) return Fail(memory.status());
    auto x = generator->SampleEuler(**memory, 0, absl::GetFlag(FLAGS_samples),
                                    absl::GetFlag(FLAGS_steps), absl::GetFlag(FLAGS_seed) + i);
    if (!x.ok()) return Fail(x.status());
    auto states = generator->Denormalize(*x).to(torch::kDouble).contiguous();
    auto acc = states.accessor<double, 2>();
    for (int64_t s = 0; s < states.size(0); ++s) {
      double pose[hand::kPoseDim];
      for (int d = 0; d < hand::kPoseDim; ++d) pose[d] = acc[s][d];
      sampled.Add(tree, obj, targets, pose);
      bool any = false;
      for (int slot = 0; slot < negrasp::model::kNumSlots; ++slot) {
        if (acc[s][negrasp::model::OccupancyDim(slot)] <= 0.5) continue;
        any = true;
        Eigen::Vector3f c(acc[s][negrasp::model::CoordinateDim(slot, 0)],
                          acc[s][negrasp::model::CoordinateDim(slot, 1)],
                          acc[s][negrasp::model::CoordinateDim(slot, 2)]);
        contact_dist_sum += tree.NearestDistance(c);
        ++contact_slots;
      }
      if (!any) ++samples_without_contacts;
    }
    double gt[hand::kPoseDim];
    for (int d = 0; d < hand::kPoseDim; ++d) gt[d] = data->grasps[rec.grasp_index].pose[d];
    reference.Add(tree, obj, targets, gt);
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int total_samples = sampled.n;
  nlohmann::json out{{"model", absl::GetFlag(FLAGS_model)},
                     {"data", absl::GetFlag(FLAGS_data)},
                     {"validation",
                      {{"loss", val->total},
                       {"grasp", val->grasp},
                       {"coord", val->coord},
                       {"occ", val->occ},
                       {"link", val->link},
                       {"link_accuracy", val->link_accuracy},
                       {"occupied_link_accuracy", val->occupied_link_accuracy}}},
                     {"instructions", recs.size()},
                     {"euler_steps", absl::GetFlag(FLAGS_steps)},
                     {"samples", sampled.ToJson()},
                     {"dataset_grasps", reference.ToJson()},
                     {"mean_contact_slot_distance_to_object_m",
                      contact_slots ? contact_dist_sum / contact_slots : 0},
                     {"share_samples_without_occupied_slot",
                      total_samples ? double(samples_without_contacts) / total_samples : 0},
                     {"sampling_seconds", secs}};
  std::printf("%s\n", out.dump(2).c_str());
  if (!absl::GetFlag(FLAGS_json).empty()) {
    std::ofstream f(absl::GetFlag(FLAGS_json));
    f << out.dump(2) << "\n";
  }
  return 0;
}
