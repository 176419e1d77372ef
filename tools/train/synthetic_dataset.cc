#include "tools/train/synthetic_dataset.h"

#include <cmath>
#include <random>

namespace negrasp::train {

dataset::Dataset MakeSyntheticDataset(int num_objects, int grasps_per_object,
                                      int points_per_object) {
  dataset::Dataset ds;
  std::mt19937 rng(42);
  std::normal_distribution<float> normal(0.f, 1.f);
  for (int o = 0; o < num_objects; ++o) {
    dataset::ObjectRecord obj;
    obj.id = "mug_" + std::to_string(o);
    obj.category = "mug";
    obj.part_names = {"mug_body", "mug_handle"};
    obj.split = o + 1 < num_objects ? dataset::Split::kTrain : dataset::Split::kTest;
    // Ellipsoids of distinct proportions, so objects differ in shape, not only in size.
    const float axes[3] = {0.04f * (1.f + 0.6f * (o % 3)), 0.04f * (1.f + 0.6f * ((o + 1) % 3)),
                           0.05f + 0.005f * (o % 4)};
    for (int i = 0; i < points_per_object; ++i) {
      std::array<float, 3> u{normal(rng), normal(rng), normal(rng)};
      const float n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      std::array<float, 3> p, nrm;
      for (int a = 0; a < 3; ++a) {
        p[a] = axes[a] * u[a] / n;
        nrm[a] = p[a] / (axes[a] * axes[a]);
      }
      const float nn = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      for (auto& c : nrm) c /= nn;
      obj.points.push_back(p);
      obj.normals.push_back(nrm);
      obj.labels.push_back(p[2] > 0 ? 1 : 0);
    }
    ds.objects.push_back(obj);
    for (int k = 0; k < grasps_per_object; ++k) {
      const int gi = static_cast<int>(ds.grasps.size());
      dataset::GraspRecord g;
      g.object_id = obj.id;
      for (int d = 0; d < dataset::kPoseDim; ++d) {
        g.pose[d] = 0.3f * std::sin(1.7f * d + o + 0.37f * k);
      }
      const int links[3] = {0, 3, 16};
      for (int s = 0; s < 3; ++s) {
        g.contacts[s].occupied = 1.f;
        g.contacts[s].link = links[s];
        g.contacts[s].xyz = obj.points[(s * 37 + o + 11 * k) % points_per_object];
      }
      ds.grasps.push_back(g);
      dataset::InstructionRecord pos;
      pos.grasp_index = gi;
      pos.object_id = obj.id;
      pos.text = (o + k) % 2 ? "grasp the mug by the handle" : "hold the mug body firmly";
      ds.positives.push_back(pos);
      dataset::InstructionRecord neg = pos;
      neg.kind = dataset::InstructionKind::kNegated;
      neg.text = "grasp the mug but never touch the handle";
      ds.neggrasp.push_back(neg);
    }
  }
  return ds;
}

}  // namespace negrasp::train
