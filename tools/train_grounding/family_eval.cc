#include "tools/train_grounding/family_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "absl/strings/str_cat.h"
#include "common/objects/objects.h"
#include "common/random/random.h"
#include "common/status/status_macros.h"

namespace negrasp::grounding_tools {
namespace {

// The target for held-out families (issue 22, item 2).
constexpr double kTargetMiou = 0.80;
constexpr double kTargetPartIou = 0.5;

// The lowest part IoU over the rows and its "category/part" name.
std::pair<double, std::string> WorstPart(const std::vector<grounding::CategoryScore>& rows) {
  std::pair<double, std::string> worst = {2.0, "-"};
  for (const grounding::CategoryScore& r : rows) {
    for (const grounding::PartScore& p : r.parts) {
      if (p.iou < worst.first) worst = {p.iou, r.category + "/" + p.part};
    }
  }
  return worst;
}

// Mean object mIoU over the rows of `categories` (the families leave out the single-part bowl and
// cup, which always score 1, so the test figures are taken over the same categories).
double MiouOver(const std::vector<grounding::CategoryScore>& rows,
                const std::set<std::string>& categories) {
  double sum = 0;
  int objects = 0;
  for (const grounding::CategoryScore& r : rows) {
    if (r.category == "all" || categories.count(r.category) == 0) continue;
    sum += r.miou * r.objects;
    objects += r.objects;
  }
  return objects > 0 ? sum / objects : 0.0;
}

const ConditionScore* FindCondition(const FamilyEval& eval, const std::string& name) {
  for (const ConditionScore& s : eval.scores) {
    if (s.condition == name) return &s;
  }
  return nullptr;
}

}  // namespace

absl::StatusOr<std::vector<grounding::LabelledCloud>> FamilyClouds(
    const std::vector<objects::ScanAugmentation>& augmentations, int instances, int num_points,
    uint64_t dataset_seed, uint64_t seed, int first_instance) {
  if (instances < 1) return absl::InvalidArgumentError("instances must be >= 1");
  std::vector<grounding::LabelledCloud> out;
  for (const objects::ShapeFamily& family : objects::ShapeFamilies()) {
    for (int i = first_instance; i < first_instance + instances; ++i) {
      ASSIGN_OR_RETURN(objects::ObjectInstance instance,
                       objects::MakeFamilyInstance(family.name, i, dataset_seed));
      ASSIGN_OR_RETURN(
          objects::ScanCloud scan,
          objects::ScanLikeCloud(instance, num_points, augmentations,
                                 random::MixSeed(seed, random::HashName(instance.id))));
      out.push_back(ToLabelledCloud(instance.id, instance, std::move(scan)));
    }
  }
  return out;
}

absl::StatusOr<Reliability> MeasureReliability(const grounding::Grounder& grounder,
                                               const std::vector<grounding::LabelledCloud>& clouds,
                                               int num_bins, const std::string& condition) {
  if (num_bins < 1) return absl::InvalidArgumentError("bins must be >= 1");
  Reliability out;
  out.condition = condition;
  std::vector<double> confidence_sum(num_bins, 0.0);
  std::vector<int64_t> right(num_bins, 0);
  out.bins.resize(num_bins);
  for (int b = 0; b < num_bins; ++b) {
    out.bins[b].lo = static_cast<double>(b) / num_bins;
    out.bins[b].hi = static_cast<double>(b + 1) / num_bins;
  }
  int64_t total_right = 0;
  double total_confidence = 0;
  for (const grounding::LabelledCloud& cloud : clouds) {
    grounding::GroundingInput input;
    input.points = cloud.points;
    input.category = cloud.category;
    input.vocabulary = cloud.part_names;  // the parser's names; index v = ground-truth label v
    if (absl::Status valid = grounding::ValidateInput(input); !valid.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(cloud.id, ": ", valid.message()));
    }
    ASSIGN_OR_RETURN(grounding::GroundingResult result, grounder.Ground(input));
    if (result.confidence.size() != cloud.labels.size() ||
        result.labels.size() != cloud.labels.size()) {
      return absl::InternalError(
          absl::StrCat(cloud.id, ": ", grounder.name(), " answered a different number of points"));
    }
    for (size_t i = 0; i < cloud.labels.size(); ++i) {
      const double c = std::clamp(static_cast<double>(result.confidence[i]), 0.0, 1.0);
      const int b = std::min(num_bins - 1, static_cast<int>(c * num_bins));
      const bool ok = result.labels[i] == cloud.labels[i];
      out.bins[b].points++;
      confidence_sum[b] += c;
      right[b] += ok;
      total_right += ok;
      total_confidence += c;
      out.points++;
    }
  }
  for (int b = 0; b < num_bins; ++b) {
    ReliabilityBin& bin = out.bins[b];
    if (bin.points == 0) continue;
    bin.mean_confidence = confidence_sum[b] / bin.points;
    bin.accuracy = static_cast<double>(right[b]) / bin.points;
    const double gap = std::abs(bin.accuracy - bin.mean_confidence);
    if (out.points > 0) out.ece += gap * bin.points / out.points;
    out.mce = std::max(out.mce, gap);
  }
  if (out.points > 0) {
    out.accuracy = static_cast<double>(total_right) / out.points;
    out.mean_confidence = total_confidence / out.points;
  }
  return out;
}

absl::StatusOr<FamilyEval> EvaluateFamilies(const grounding::Grounder& grounder,
                                            const dataset::Dataset& data,
                                            const FamilyEvalOptions& options) {
  FamilyEval eval;
  // In distribution: the stored test clouds, then the test objects regenerated and resampled,
  // clean and from one view (scan_eval.h).
  ScanEvalOptions scan;
  scan.conditions = {"clean", "single_view"};
  scan.num_points = options.num_points;
  scan.repeats = options.test_repeats;
  scan.seed = options.seed;
  ASSIGN_OR_RETURN(eval.scores, EvaluateScanConditions(grounder, data, scan));
  for (ConditionScore& s : eval.scores) {
    s.condition = s.condition == "dataset" ? "test (stored)" : "test " + s.condition;
  }
  ASSIGN_OR_RETURN(std::vector<grounding::LabelledCloud> test_clean,
                   ScanClouds(data, dataset::Split::kTest, {}, options.num_points,
                              options.test_repeats, options.seed));
  ASSIGN_OR_RETURN(Reliability test_reliability,
                   MeasureReliability(grounder, test_clean, options.bins, "test clean"));
  eval.reliability.push_back(std::move(test_reliability));

  const std::vector<std::pair<std::string, std::vector<objects::ScanAugmentation>>> family_conds = {
      {"families clean", {}}, {"families single_view", {objects::ScanAugmentation::kSingleView}}};
  for (const auto& [name, augs] : family_conds) {
    ASSIGN_OR_RETURN(std::vector<grounding::LabelledCloud> clouds,
                     FamilyClouds(augs, options.instances, options.num_points, data.manifest.seed,
                                  options.seed));
    ASSIGN_OR_RETURN(
        std::vector<grounding::CategoryScore> rows,
        grounding::EvaluateCategories(grounder, clouds, {}, grounding::NameStyle::kParser));
    eval.scores.push_back({name, std::move(rows)});
    ASSIGN_OR_RETURN(Reliability r, MeasureReliability(grounder, clouds, options.bins, name));
    eval.reliability.push_back(std::move(r));
  }
  return eval;
}

absl::StatusOr<std::vector<ConditionScore>> EvaluateValidation(
    const grounding::Grounder& grounder, const std::vector<grounding::LabelledCloud>& held_out,
    const FamilyEvalOptions& options, int first_instance, uint64_t dataset_seed) {
  if (first_instance < options.instances) {
    return absl::InvalidArgumentError(
        absl::StrCat("validation families from instance ", first_instance,
                     " would overlap the reported ones (0..", options.instances - 1, ")"));
  }
  if (held_out.empty()) return absl::InvalidArgumentError("no held-out training object");
  std::vector<ConditionScore> scores;
  ASSIGN_OR_RETURN(
      std::vector<grounding::CategoryScore> rows,
      grounding::EvaluateCategories(grounder, held_out, {}, grounding::NameStyle::kParser));
  scores.push_back({"validation objects", std::move(rows)});
  const std::vector<std::pair<std::string, std::vector<objects::ScanAugmentation>>> conds = {
      {"validation families clean", {}},
      {"validation families single_view", {objects::ScanAugmentation::kSingleView}}};
  for (const auto& [name, augs] : conds) {
    ASSIGN_OR_RETURN(std::vector<grounding::LabelledCloud> clouds,
                     FamilyClouds(augs, options.instances, options.num_points, dataset_seed,
                                  options.seed, first_instance));
    ASSIGN_OR_RETURN(
        rows, grounding::EvaluateCategories(grounder, clouds, {}, grounding::NameStyle::kParser));
    scores.push_back({name, std::move(rows)});
  }
  return scores;
}

std::string FormatFamilyReport(const FamilyEval& eval) {
  char cell[256];
  std::string out =
      "#### Held-out families\n\n| category | family | shape | held-out setting | family range | "
      "training range |\n|---|---|---|---|---|---|\n";
  for (const objects::ShapeFamily& f : objects::ShapeFamilies()) {
    std::vector<objects::SettingDraw> draws;
    const bool built = objects::MakeFamilyInstance(f.name, 0, 0, &draws).ok();
    for (const objects::HeldOutSetting& h : f.settings) {
      std::string train = "?";
      for (const objects::SettingDraw& d : draws) {
        if (built && d.setting == h.setting) {
          std::snprintf(cell, sizeof(cell), "%g-%g", d.train_lo, d.train_hi);
          train = cell;
        }
      }
      std::snprintf(cell, sizeof(cell), "%g-%g", h.lo, h.hi);
      out += "| " + f.category + " | " + f.name + " | " + f.what + " | " + h.setting + " | " +
             cell + " | " + train + " |\n";
    }
  }

  // Like for like: every figure over the categories that have a family.
  std::set<std::string> family_categories;
  for (const objects::ShapeFamily& f : objects::ShapeFamilies()) {
    family_categories.insert(f.category);
  }
  std::snprintf(cell, sizeof(cell),
                "\n#### Drops and the target\n\nmIoU over the %zu categories with a family "
                "(bowl and cup, one part each, left out of every figure here).\n\n"
                "| comparison | mIoU | against | drop |\n|---|---|---|---|\n",
                family_categories.size());
  out += cell;
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"families clean", "test clean"},
      {"families single_view", "families clean"},
      {"families single_view", "test single_view"},
      {"test single_view", "test clean"}};
  for (const auto& [a, b] : pairs) {
    const ConditionScore* sa = FindCondition(eval, a);
    const ConditionScore* sb = FindCondition(eval, b);
    if (sa == nullptr || sb == nullptr) continue;
    const double ma = MiouOver(sa->rows, family_categories);
    const double mb = MiouOver(sb->rows, family_categories);
    std::snprintf(cell, sizeof(cell), "| %s | %.3f | %s %.3f | %+.3f |\n", a.c_str(), ma, b.c_str(),
                  mb, ma - mb);
    out += cell;
  }
  out += "\n";
  for (const std::string name : {"families clean", "families single_view"}) {
    const ConditionScore* s = FindCondition(eval, name);
    if (s == nullptr) continue;
    const double miou = s->rows.back().miou;
    const auto [worst, part] = WorstPart(s->rows);
    int low = 0;
    for (const grounding::CategoryScore& r : s->rows) {
      for (const grounding::PartScore& p : r.parts) low += p.iou < kTargetPartIou;
    }
    const bool met = miou >= kTargetMiou && low == 0;
    std::snprintf(cell, sizeof(cell),
                  "- Target on %s (mIoU >= %.2f, no part below %.1f): **%s** (mIoU %.3f, %d "
                  "parts below %.1f, worst %s %.3f).\n",
                  name.c_str(), kTargetMiou, kTargetPartIou, met ? "met" : "missed", miou, low,
                  kTargetPartIou, part.c_str(), worst);
    out += cell;
  }

  out += "\n" + FormatScanReport(eval.scores);

  // "errors at >= 0.9": the share of wrong points that a confidence threshold of 0.9 would miss.
  out +=
      "\n#### Reliability of the per-point confidence\n\n| condition | points | accuracy | mean "
      "confidence | ECE | MCE | points < 0.9 | accuracy < 0.9 | errors at >= 0.9 |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const Reliability& r : eval.reliability) {
    int64_t low = 0;
    double low_right = 0, errors = 0, high_errors = 0;
    for (const ReliabilityBin& b : r.bins) {
      const double wrong = b.points * (1.0 - b.accuracy);
      errors += wrong;
      if (b.lo >= 0.9 - 1e-9) {
        high_errors += wrong;
      } else {
        low += b.points;
        low_right += b.points * b.accuracy;
      }
    }
    std::snprintf(
        cell, sizeof(cell), "| %s | %lld | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n",
        r.condition.c_str(), static_cast<long long>(r.points), r.accuracy, r.mean_confidence, r.ece,
        r.mce, static_cast<double>(low) / std::max<int64_t>(1, r.points),
        low > 0 ? low_right / low : 0.0, errors > 0 ? high_errors / errors : 0.0);
    out += cell;
  }
  for (const Reliability& r : eval.reliability) {
    out +=
        "\n" + r.condition +
        " (bins of confidence; share of points; accuracy − confidence):\n\n| confidence | points "
        "| share | mean confidence | accuracy | gap |\n|---|---|---|---|---|---|\n";
    for (const ReliabilityBin& b : r.bins) {
      if (b.points == 0) {
        std::snprintf(cell, sizeof(cell), "| %.1f-%.1f | 0 | 0.000 | - | - | - |\n", b.lo, b.hi);
      } else {
        std::snprintf(cell, sizeof(cell), "| %.1f-%.1f | %lld | %.3f | %.3f | %.3f | %+.3f |\n",
                      b.lo, b.hi, static_cast<long long>(b.points),
                      static_cast<double>(b.points) / std::max<int64_t>(1, r.points),
                      b.mean_confidence, b.accuracy, b.accuracy - b.mean_confidence);
      }
      out += cell;
    }
  }
  return out;
}

std::string ReliabilityCsv(const FamilyEval& eval) {
  std::string out = "condition,lo,hi,points,mean_confidence,accuracy\n";
  char line[256];
  for (const Reliability& r : eval.reliability) {
    for (const ReliabilityBin& b : r.bins) {
      std::snprintf(line, sizeof(line), "%s,%.3f,%.3f,%lld,%.6f,%.6f\n", r.condition.c_str(), b.lo,
                    b.hi, static_cast<long long>(b.points), b.mean_confidence, b.accuracy);
      out += line;
    }
  }
  return out;
}

}  // namespace negrasp::grounding_tools
