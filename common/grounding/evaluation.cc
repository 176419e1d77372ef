#include "common/grounding/evaluation.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "absl/strings/str_cat.h"
#include "common/grounding/names.h"
#include "common/ontology/ontology.h"

namespace negrasp::grounding {

LabelledCloud CloudFromRecord(const dataset::ObjectRecord& record) {
  LabelledCloud c;
  c.id = record.id;
  c.category = record.category;
  c.part_names = record.part_names;
  c.labels = record.labels;
  c.points.reserve(record.points.size());
  for (const auto& p : record.points) c.points.emplace_back(p[0], p[1], p[2]);
  return c;
}

std::vector<LabelledCloud> CloudsOfSplit(const dataset::Dataset& data, dataset::Split split) {
  std::vector<LabelledCloud> out;
  for (const auto& o : data.objects) {
    if (o.split == split) out.push_back(CloudFromRecord(o));
  }
  return out;
}

double SetIoU(const std::vector<int32_t>& pred, int32_t p, const std::vector<int32_t>& truth,
              int32_t t) {
  int64_t inter = 0, uni = 0;
  for (size_t i = 0; i < pred.size() && i < truth.size(); ++i) {
    const bool a = pred[i] == p, b = truth[i] == t;
    inter += a && b;
    uni += a || b;
  }
  return uni == 0 ? 1.0 : static_cast<double>(inter) / static_cast<double>(uni);
}

absl::StatusOr<std::vector<CategoryScore>> EvaluateCategories(
    const Grounder& grounder, const std::vector<LabelledCloud>& clouds,
    const std::vector<dataset::InstructionRecord>& neggrasp, NameStyle style) {
  struct Acc {
    int objects = 0, cases = 0, empty = 0;
    double miou = 0, fiou = 0;
    std::vector<PartScore> parts;
  };
  std::map<std::string, Acc> by_category;
  Acc all;
  std::map<std::string, const LabelledCloud*> by_id;
  for (const LabelledCloud& c : clouds) by_id[c.id] = &c;
  std::map<std::string, std::vector<const dataset::InstructionRecord*>> cases_of;
  for (const auto& r : neggrasp) {
    if (by_id.count(r.object_id)) cases_of[r.object_id].push_back(&r);
  }

  for (const LabelledCloud& cloud : clouds) {
    // The vocabulary is the cloud's part list, named in `style`; index v = ground-truth label v.
    GroundingInput input;
    input.points = cloud.points;
    input.category = cloud.category;
    for (size_t v = 0; v < cloud.part_names.size(); ++v) {
      const ontology::CategorySpec* spec = ontology::FindCategory(cloud.category);
      const int part = spec ? ontology::PartIndex(*spec, cloud.part_names[v]) : -1;
      input.vocabulary.push_back(style == NameStyle::kHeldOut && part >= 0
                                     ? HeldOutName(cloud.category, part)
                                     : cloud.part_names[v]);
    }
    absl::Status valid = ValidateInput(input);
    if (!valid.ok())
      return absl::InvalidArgumentError(absl::StrCat(cloud.id, ": ", valid.message()));
    absl::StatusOr<GroundingResult> result = grounder.Ground(input);
    if (!result.ok()) return result.status();
    double sum = 0;
    Acc& acc = by_category[cloud.category];
    if (acc.parts.empty()) {
      for (const std::string& name : cloud.part_names) acc.parts.push_back({name});
    }
    for (size_t v = 0; v < cloud.part_names.size(); ++v) {
      const double iou =
          SetIoU(result->labels, static_cast<int32_t>(v), cloud.labels, static_cast<int32_t>(v));
      sum += iou;
      if (v < acc.parts.size() && acc.parts[v].part == cloud.part_names[v]) {
        acc.parts[v].objects++;
        acc.parts[v].iou += iou;
        acc.parts[v].absent += std::find(cloud.labels.begin(), cloud.labels.end(),
                                         static_cast<int32_t>(v)) == cloud.labels.end();
      }
    }
    const double miou = cloud.part_names.empty() ? 1.0 : sum / cloud.part_names.size();
    acc.objects++;
    acc.miou += miou;
    all.objects++;
    all.miou += miou;
    // F for each case: the points labelled with the case's forbidden name.
    for (const dataset::InstructionRecord* r : cases_of[cloud.id]) {
      int32_t v = -1;
      for (size_t k = 0; k < cloud.part_names.size(); ++k) {
        if (cloud.part_names[k] == r->forbidden_part) v = static_cast<int32_t>(k);
      }
      if (v < 0) continue;
      GroundingInput with_forbidden = input;
      with_forbidden.forbidden = {input.vocabulary[v]};
      GroundingResult region = *result;
      FillForbiddenRegion(with_forbidden, &region);
      const double iou = SetIoU(region.labels, v, cloud.labels, v);
      const bool empty = region.forbidden_indices.empty();
      acc.cases++;
      acc.fiou += iou;
      acc.empty += empty;
      all.cases++;
      all.fiou += iou;
      all.empty += empty;
    }
  }
  std::vector<CategoryScore> rows;
  auto row = [](const std::string& name, const Acc& a) {
    CategoryScore s;
    s.category = name;
    s.objects = a.objects;
    s.miou = a.objects ? a.miou / a.objects : 0;
    s.neggrasp_cases = a.cases;
    s.forbidden_iou = a.cases ? a.fiou / a.cases : 0;
    s.empty_regions = a.empty;
    s.parts = a.parts;
    for (PartScore& p : s.parts) {
      if (p.objects > 0) p.iou /= p.objects;
    }
    return s;
  };
  for (const ontology::CategorySpec& c : ontology::Categories()) {
    auto it = by_category.find(c.name);
    if (it != by_category.end()) rows.push_back(row(c.name, it->second));
  }
  for (const auto& [name, acc] : by_category) {
    if (ontology::CategoryIndex(name) < 0) rows.push_back(row(name, acc));
  }
  rows.push_back(row("all", all));
  return rows;
}

std::string FormatTable(const std::vector<CategoryScore>& rows) {
  std::string out =
      "| category | test objects | mIoU | NegGrasp cases | forbidden-region IoU | empty F |\n"
      "|---|---|---|---|---|---|\n";
  char line[256];
  for (const CategoryScore& r : rows) {
    char fiou[32] = "-";  // no NegGrasp case (single-part categories)
    if (r.neggrasp_cases > 0) std::snprintf(fiou, sizeof(fiou), "%.3f", r.forbidden_iou);
    std::snprintf(line, sizeof(line), "| %s | %d | %.3f | %d | %s | %d |\n", r.category.c_str(),
                  r.objects, r.miou, r.neggrasp_cases, fiou, r.empty_regions);
    out += line;
  }
  return out;
}

}  // namespace negrasp::grounding
