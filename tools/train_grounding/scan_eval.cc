#include "tools/train_grounding/scan_eval.h"

#include <cstdio>
#include <cstdlib>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/objects/objects.h"
#include "common/random/random.h"
#include "common/status/status_macros.h"

namespace negrasp::grounding_tools {
namespace {

// The instance index of an objects::InstanceId ("mug_0007" -> 7), or -1.
int InstanceIndex(const dataset::ObjectRecord& record) {
  const std::string prefix = record.category + "_";
  const std::string& id = record.id;
  int index = -1;
  if (id.size() != prefix.size() + 4 || id.compare(0, prefix.size(), prefix) != 0 ||
      !absl::SimpleAtoi(id.substr(prefix.size()), &index)) {
    return -1;
  }
  return index;
}

const grounding::CategoryScore* FindRow(const ConditionScore& s, const std::string& category) {
  for (const grounding::CategoryScore& r : s.rows) {
    if (r.category == category) return &r;
  }
  return nullptr;
}

}  // namespace

grounding::LabelledCloud ToLabelledCloud(std::string id, const objects::ObjectInstance& instance,
                                         objects::ScanCloud scan) {
  grounding::LabelledCloud cloud;
  cloud.id = std::move(id);
  cloud.category = instance.category_name;
  cloud.part_names = instance.part_names;
  cloud.points = std::move(scan.cloud.points);
  cloud.labels.assign(scan.cloud.labels.begin(), scan.cloud.labels.end());
  return cloud;
}

absl::StatusOr<std::vector<grounding::LabelledCloud>> ScanClouds(
    const dataset::Dataset& data, dataset::Split split,
    const std::vector<objects::ScanAugmentation>& augmentations, int num_points, int repeats,
    uint64_t seed, const objects::ScanAugmentBounds& bounds) {
  std::vector<grounding::LabelledCloud> out;
  for (const dataset::ObjectRecord& record : data.objects) {
    if (record.split != split) continue;
    const int index = InstanceIndex(record);
    if (index < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("object id '", record.id, "' is not <category>_<4-digit index>"));
    }
    ASSIGN_OR_RETURN(objects::ObjectInstance instance,
                     objects::MakeInstance(record.category, index, data.manifest.seed));
    if (instance.id != record.id || instance.part_names != record.part_names) {
      return absl::FailedPreconditionError(absl::StrCat(
          record.id, ": the generator no longer makes this object (id or part names differ)"));
    }
    for (int r = 0; r < repeats; ++r) {
      const uint64_t cloud_seed =
          random::MixSeed(random::MixSeed(seed, r), random::HashName(record.id));
      ASSIGN_OR_RETURN(
          objects::ScanCloud scan,
          objects::ScanLikeCloud(instance, num_points, augmentations, cloud_seed, bounds));
      out.push_back(ToLabelledCloud(repeats > 1 ? absl::StrCat(record.id, "#", r) : record.id,
                                    instance, std::move(scan)));
    }
  }
  return out;
}

absl::StatusOr<std::vector<grounding::LabelledCloud>> AugmentedTrainingClouds(
    const dataset::Dataset& data, const std::string& conditions, int copies, int num_points,
    uint64_t seed, const objects::ScanAugmentBounds& bounds) {
  std::vector<grounding::LabelledCloud> out =
      grounding::CloudsOfSplit(data, dataset::Split::kTrain);
  if (conditions.empty()) return out;
  if (copies < 1) return absl::InvalidArgumentError("augment_copies must be >= 1");
  const uint64_t train_seed = random::MixSeed(seed, random::HashName("train"));
  for (absl::string_view piece : absl::StrSplit(conditions, ';', absl::SkipEmpty())) {
    const std::string condition(piece);
    ASSIGN_OR_RETURN(std::vector<objects::ScanAugmentation> augs,
                     objects::ParseAugmentations(condition));
    ASSIGN_OR_RETURN(std::vector<grounding::LabelledCloud> clouds,
                     ScanClouds(data, dataset::Split::kTrain, augs, num_points, copies,
                                random::MixSeed(train_seed, random::HashName(condition)), bounds));
    for (grounding::LabelledCloud& c : clouds) {
      c.id = absl::StrCat(c.id, "@", objects::AugmentationLabel(augs));
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::string BaseObjectId(const std::string& cloud_id) {
  return cloud_id.substr(0, cloud_id.find_first_of("#@"));
}

absl::StatusOr<std::vector<ConditionScore>> EvaluateScanConditions(
    const grounding::Grounder& grounder, const dataset::Dataset& data,
    const ScanEvalOptions& options) {
  if (options.repeats < 1) return absl::InvalidArgumentError("repeats must be >= 1");
  std::vector<ConditionScore> scores;
  // NegGrasp cases name their object by id; a repeat "mug_0007#2" gets mug_0007's cases.
  auto cases_for = [&](const std::vector<grounding::LabelledCloud>& clouds) {
    std::vector<dataset::InstructionRecord> cases;
    for (const grounding::LabelledCloud& c : clouds) {
      const std::string base = c.id.substr(0, c.id.find('#'));
      for (const dataset::InstructionRecord& r : data.neggrasp) {
        if (r.object_id != base) continue;
        cases.push_back(r);
        cases.back().object_id = c.id;
      }
    }
    return cases;
  };
  const std::vector<grounding::LabelledCloud> stored =
      grounding::CloudsOfSplit(data, dataset::Split::kTest);
  ASSIGN_OR_RETURN(std::vector<grounding::CategoryScore> stored_rows,
                   grounding::EvaluateCategories(grounder, stored, cases_for(stored),
                                                 grounding::NameStyle::kParser));
  scores.push_back({"dataset", std::move(stored_rows)});
  for (const std::string& condition : options.conditions) {
    ASSIGN_OR_RETURN(std::vector<objects::ScanAugmentation> augs,
                     objects::ParseAugmentations(condition));
    ASSIGN_OR_RETURN(std::vector<grounding::LabelledCloud> clouds,
                     ScanClouds(data, dataset::Split::kTest, augs, options.num_points,
                                options.repeats, options.seed));
    ASSIGN_OR_RETURN(std::vector<grounding::CategoryScore> rows,
                     grounding::EvaluateCategories(grounder, clouds, cases_for(clouds),
                                                   grounding::NameStyle::kParser));
    scores.push_back({objects::AugmentationLabel(augs), std::move(rows)});
  }
  return scores;
}

std::string FormatScanReport(const std::vector<ConditionScore>& scores) {
  if (scores.empty()) return "";
  char cell[256];
  const double base = scores.front().rows.back().miou;
  std::string out =
      "| condition | clouds | mIoU | drop | parts < 0.5 | worst part | NegGrasp cases | "
      "forbidden-region IoU | empty F |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ConditionScore& s : scores) {
    const grounding::CategoryScore& all = s.rows.back();
    int parts = 0, low = 0;
    const grounding::PartScore* worst = nullptr;
    std::string worst_name = "-";
    for (const grounding::CategoryScore& r : s.rows) {
      for (const grounding::PartScore& p : r.parts) {
        ++parts;
        low += p.iou < 0.5;
        if (worst == nullptr || p.iou < worst->iou) {
          worst = &p;
          worst_name = p.part;
        }
      }
    }
    char worst_cell[96] = "-", fiou[32] = "-";  // "-": no part or no NegGrasp case
    if (worst != nullptr) {
      std::snprintf(worst_cell, sizeof(worst_cell), "%s %.3f", worst_name.c_str(), worst->iou);
    }
    if (all.neggrasp_cases > 0) std::snprintf(fiou, sizeof(fiou), "%.3f", all.forbidden_iou);
    std::snprintf(cell, sizeof(cell), "| %s | %d | %.3f | %+.3f | %d of %d | %s | %d | %s | %d |\n",
                  s.condition.c_str(), all.objects, all.miou, all.miou - base, low, parts,
                  worst_cell, all.neggrasp_cases, fiou, all.empty_regions);
    out += cell;
  }
  // Per category and per part, one column per condition.
  std::string header, rule = "|---|";
  for (const ConditionScore& s : scores) {
    header += " " + s.condition + " |";
    rule += "---|";
  }
  out += "\n#### mIoU per category (clouds per condition in brackets)\n\n| category |" + header +
         "\n" + rule + "\n";
  for (const grounding::CategoryScore& r : scores.front().rows) {
    out += "| " + r.category + " |";
    for (const ConditionScore& s : scores) {
      const grounding::CategoryScore* row = FindRow(s, r.category);
      if (row == nullptr) {
        out += " - |";
        continue;
      }
      std::snprintf(cell, sizeof(cell), " %.3f (%d) |", row->miou, row->objects);
      out += cell;
    }
    out += "\n";
  }
  out +=
      "\n#### IoU per part (in brackets: clouds holding no point of the part)\n\n"
      "| category | part |" +
      header + "\n|---" + rule + "\n";
  for (const grounding::CategoryScore& r : scores.front().rows) {
    for (size_t p = 0; p < r.parts.size(); ++p) {
      out += "| " + r.category + " | " + r.parts[p].part + " |";
      for (const ConditionScore& s : scores) {
        const grounding::CategoryScore* row = FindRow(s, r.category);
        if (row == nullptr || p >= row->parts.size()) {
          out += " - |";
          continue;
        }
        const grounding::PartScore& part = row->parts[p];
        if (part.absent > 0) {
          std::snprintf(cell, sizeof(cell), " %.3f (%d) |", part.iou, part.absent);
        } else {
          std::snprintf(cell, sizeof(cell), " %.3f |", part.iou);
        }
        out += cell;
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace negrasp::grounding_tools
