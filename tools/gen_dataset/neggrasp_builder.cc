#include "tools/gen_dataset/neggrasp_builder.h"

#include <map>

namespace negrasp::gen_dataset {

std::vector<ContestedPart> MineContestedParts(const dataset::Dataset& ds, float touch_m,
                                              float avoid_m) {
  std::map<std::pair<int, int>, ContestedPart> found;
  std::map<std::string, int> object_index;
  for (size_t i = 0; i < ds.objects.size(); ++i) object_index[ds.objects[i].id] = i;
  for (size_t g = 0; g < ds.grasps.size(); ++g) {
    const dataset::GraspRecord& grasp = ds.grasps[g];
    auto it = object_index.find(grasp.object_id);
    if (it == object_index.end()) continue;
    for (size_t p = 0; p < grasp.part_clearance_m.size(); ++p) {
      const float c = grasp.part_clearance_m[p];
      ContestedPart& cp = found[{it->second, static_cast<int>(p)}];
      cp.object_index = it->second;
      cp.part = static_cast<int>(p);
      if (c < touch_m) cp.touching.push_back(static_cast<int>(g));
      if (c > avoid_m) cp.avoiding.push_back(static_cast<int>(g));
    }
  }
  std::vector<ContestedPart> out;
  for (auto& [key, cp] : found) {
    if (!cp.touching.empty() && !cp.avoiding.empty()) out.push_back(std::move(cp));
  }
  return out;
}

instructions::GraspFacts FactsOf(const dataset::Dataset& ds, int grasp_index) {
  const dataset::GraspRecord& g = ds.grasps[grasp_index];
  const dataset::ObjectRecord& o = ds.objects[ds.ObjectIndex(g.object_id)];
  instructions::GraspFacts f;
  f.category = o.category;
  f.part_names = o.part_names;
  for (int l = 0; l < instructions::kNumLinks; ++l) f.link_contact_part[l] = g.link_contact_part[l];
  f.touched_parts.assign(g.touched_parts.begin(), g.touched_parts.end());
  return f;
}

BuildReport BuildInstructions(dataset::Dataset* ds, const BuildOptions& options) {
  BuildReport report;
  ds->positives.clear();
  ds->neggrasp.clear();
  std::map<std::string, int> object_index;
  for (size_t i = 0; i < ds->objects.size(); ++i) object_index[ds->objects[i].id] = i;

  // Positives: DexGYS-style, one (or more) per grasp.
  for (size_t g = 0; g < ds->grasps.size(); ++g) {
    const instructions::GraspFacts facts = FactsOf(*ds, static_cast<int>(g));
    if (facts.touched_parts.empty()) continue;
    for (int k = 0; k < options.positives_per_grasp; ++k) {
      const instructions::PositiveInstruction p =
          instructions::WritePositive(facts, options.seed * 1000003ull + g * 16 + k);
      dataset::InstructionRecord r;
      r.grasp_index = static_cast<int>(g);
      r.object_id = ds->grasps[g].object_id;
      r.text = p.text;
      r.kind = dataset::InstructionKind::kPositive;
      r.target_parts = p.target_parts;
      r.intent = p.intent;
      ds->positives.push_back(std::move(r));
    }
  }

  // NegGrasp: pair every avoiding grasp with the contested part, per split.
  const std::vector<ContestedPart> contested = MineContestedParts(*ds);
  report.contested_parts = static_cast<int>(contested.size());
  for (dataset::Split split : {dataset::Split::kTrain, dataset::Split::kTest}) {
    std::vector<instructions::NegatedRequest> requests;
    std::vector<int> request_grasp;
    for (const ContestedPart& cp : contested) {
      const dataset::ObjectRecord& o = ds->objects[cp.object_index];
      if (o.split != split) continue;
      for (int g : cp.avoiding) {
        instructions::NegatedRequest req;
        req.facts = FactsOf(*ds, g);
        req.forbidden_part = o.part_names[cp.part];
        req.avoid_margin_m = ds->grasps[g].part_clearance_m[cp.part];
        requests.push_back(std::move(req));
        request_grasp.push_back(g);
      }
    }
    report.cases += static_cast<int>(requests.size());
    instructions::NegGraspOptions neg = options.negated;
    neg.seed = options.seed * 2654435761ull + (split == dataset::Split::kTest ? 1 : 0);
    if (split == dataset::Split::kTest && options.test_writer) neg.writer = options.test_writer;
    const instructions::NegGraspResult result = instructions::GenerateNegGrasp(requests, neg);
    (split == dataset::Split::kTrain ? report.train : report.test) = result.stats;
    for (size_t i = 0; i < requests.size(); ++i) {
      if (!result.instructions[i]) continue;
      const instructions::NegatedInstruction& inst = *result.instructions[i];
      dataset::InstructionRecord r;
      r.grasp_index = request_grasp[i];
      r.object_id = ds->grasps[request_grasp[i]].object_id;
      r.text = inst.text;
      r.kind = dataset::InstructionKind::kNegated;
      r.forbidden_part = inst.forbidden_part;
      r.target_parts = inst.target_parts;
      r.tone = inst.tone;
      r.clause_order = inst.clause_order;
      r.expression = inst.expression;
      r.has_reason = inst.has_reason;
      ds->neggrasp.push_back(std::move(r));
    }
  }
  return report;
}

}  // namespace negrasp::gen_dataset
