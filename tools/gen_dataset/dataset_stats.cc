#include "tools/gen_dataset/dataset_stats.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

#include "absl/strings/str_format.h"
#include "common/instructions/instructions.h"

namespace negrasp::gen_dataset {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + mid));
  return m;
}

}  // namespace

DatasetStats ComputeStats(const dataset::Dataset& ds) {
  DatasetStats s;
  s.objects = static_cast<int>(ds.objects.size());
  std::map<std::string, int> object_index;
  for (size_t i = 0; i < ds.objects.size(); ++i) {
    object_index[ds.objects[i].id] = static_cast<int>(i);
    (ds.objects[i].split == dataset::Split::kTrain ? s.objects_train : s.objects_test)++;
  }
  s.grasps = static_cast<int>(ds.grasps.size());
  std::vector<double> pen;
  double links = 0.0;
  for (const auto& g : ds.grasps) {
    for (int32_t p : g.link_contact_part) links += p >= 0;
    pen.push_back(g.penetration_m * 1000.0);
  }
  if (!ds.grasps.empty()) s.mean_contact_links = links / ds.grasps.size();
  s.median_penetration_mm = Median(pen);
  s.positives = static_cast<int>(ds.positives.size());

  s.negated = static_cast<int>(ds.neggrasp.size());
  std::set<std::string> scenes, categories, test_objects, test_categories;
  std::set<std::pair<std::string, std::string>> pairs, cells;
  std::vector<double> margins;
  // Groups per (split, category, part).
  std::map<std::tuple<int, std::string, std::string>, std::vector<std::string>> groups;
  std::map<int, std::map<std::string, int>> expr_per_split;
  std::map<int, int> per_split;
  double chars = 0.0;
  int reasons = 0, targets = 0;
  for (const auto& in : ds.neggrasp) {
    const auto it = object_index.find(in.object_id);
    if (it == object_index.end()) continue;
    const dataset::ObjectRecord& o = ds.objects[it->second];
    const int split = static_cast<int>(o.split);
    ++per_split[split];
    (o.split == dataset::Split::kTrain ? s.negated_train : s.negated_test)++;
    scenes.insert(o.id);
    categories.insert(o.category);
    pairs.insert({o.id, in.forbidden_part});
    if (o.split == dataset::Split::kTest) {
      test_objects.insert(o.id);
      test_categories.insert(o.category);
      cells.insert({o.category, in.forbidden_part});
      ++s.test_cell_counts[o.category + "/" + in.forbidden_part];
    }
    const auto& parts = o.part_names;
    const auto pit = std::find(parts.begin(), parts.end(), in.forbidden_part);
    if (pit != parts.end() && in.grasp_index >= 0 &&
        in.grasp_index < static_cast<int>(ds.grasps.size())) {
      margins.push_back(ds.grasps[in.grasp_index].part_clearance_m[pit - parts.begin()] * 1000.0);
    }
    groups[{split, o.category, in.forbidden_part}].push_back(in.text);
    ++expr_per_split[split][in.expression];
    ++s.expressions[in.expression];
    ++s.tones[in.tone];
    ++s.clause_orders[in.clause_order];
    chars += in.text.size();
    reasons += in.has_reason;
    targets += !in.target_parts.empty();
  }
  s.scenes = static_cast<int>(scenes.size());
  s.scene_part_pairs = static_cast<int>(pairs.size());
  s.categories = static_cast<int>(categories.size());
  s.test_objects = static_cast<int>(test_objects.size());
  s.test_categories = static_cast<int>(test_categories.size());
  s.test_cells = static_cast<int>(cells.size());
  s.median_avoid_margin_mm = Median(margins);
  if (s.negated > 0) {
    s.mean_characters = chars / s.negated;
    s.reason_share = static_cast<double>(reasons) / s.negated;
    s.target_share = static_cast<double>(targets) / s.negated;
  }
  for (const auto& [split, counts] : expr_per_split) {
    for (const auto& [id, c] : counts) {
      s.max_expression_share =
          std::max(s.max_expression_share, static_cast<double>(c) / per_split[split]);
    }
  }

  std::vector<double> pairwise, nearest;
  std::map<int, std::set<std::string>> seen;
  for (const auto& [key, texts] : groups) {
    // Bound the pair count of very large groups with a fixed stride (deterministic).
    const size_t n = texts.size();
    const size_t stride = n > 400 ? n / 400 : 1;
    std::vector<double> best(n, 0.0);
    for (size_t a = 0; a < n; a += stride) {
      for (size_t b = a + 1; b < n; ++b) {
        const double sim = instructions::FourGramSimilarity(texts[a], texts[b]);
        pairwise.push_back(sim);
        best[a] = std::max(best[a], sim);
        best[b] = std::max(best[b], sim);
        s.max_similarity = std::max(s.max_similarity, sim);
      }
    }
    if (n > 1) nearest.insert(nearest.end(), best.begin(), best.end());
    for (const auto& t : texts) {
      if (!seen[std::get<0>(key)].insert(t).second) ++s.duplicate_sentences;
    }
  }
  s.median_pairwise_similarity = Median(pairwise);
  s.median_nearest_similarity = Median(nearest);
  return s;
}

std::string FormatStats(const DatasetStats& s) {
  std::ostringstream o;
  o << absl::StrFormat("objects            %d (train %d, test %d)\n", s.objects, s.objects_train,
                       s.objects_test);
  o << absl::StrFormat(
      "grasps             %d (mean links in contact %.2f, median penetration "
      "%.2f mm)\n",
      s.grasps, s.mean_contact_links, s.median_penetration_mm);
  o << absl::StrFormat("positives          %d\n", s.positives);
  o << absl::StrFormat(
      "NegGrasp           %d instructions (train %d, test %d)   [paper: 6,928 "
      "(4,085 / 2,843)]\n",
      s.negated, s.negated_train, s.negated_test);
  o << absl::StrFormat("scenes             %d   [paper: 672]\n", s.scenes);
  o << absl::StrFormat("(scene, part)      %d   [paper: 787]\n", s.scene_part_pairs);
  o << absl::StrFormat("categories         %d   [paper: 20]\n", s.categories);
  o << absl::StrFormat(
      "test               %d objects, %d categories, %d cells   [paper: 135, "
      "15, 27]\n",
      s.test_objects, s.test_categories, s.test_cells);
  o << absl::StrFormat("avoidance margin   median %.1f mm   [paper: 26.4 mm]\n",
                       s.median_avoid_margin_mm);
  o << absl::StrFormat(
      "4-gram similarity  median pairwise %.3f, median nearest %.3f, max %.3f "
      "  [paper: median 0.292, bound 0.55]\n",
      s.median_pairwise_similarity, s.median_nearest_similarity, s.max_similarity);
  o << absl::StrFormat("identical pairs    %d\n", s.duplicate_sentences);
  o << absl::StrFormat("mean characters    %.1f   [paper: 107]\n", s.mean_characters);
  o << absl::StrFormat("with a reason      %.1f %%   [paper: 15 %%]\n", 100.0 * s.reason_share);
  o << absl::StrFormat("names a target     %.1f %%   [paper: ~75 %%]\n", 100.0 * s.target_share);
  o << absl::StrFormat("max expression     %.1f %% of a split   [cap 25 %%]\n",
                       100.0 * s.max_expression_share);
  auto dump = [&](const char* name, const std::map<std::string, int>& m) {
    o << name;
    for (const auto& [k, v] : m) o << " " << k << "=" << v;
    o << "\n";
  };
  dump("expressions       ", s.expressions);
  dump("tones             ", s.tones);
  dump("clause orders     ", s.clause_orders);
  dump("test cells        ", s.test_cell_counts);
  return o.str();
}

}  // namespace negrasp::gen_dataset
