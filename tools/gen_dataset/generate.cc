#include "tools/gen_dataset/generate.h"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/objects/objects.h"
#include "common/ontology/ontology.h"
#include "nlohmann/json.hpp"

namespace negrasp::gen_dataset {
namespace {

double Share(int64_t part, int64_t whole) {
  return whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

dataset::ObjectRecord ToRecord(const objects::ObjectInstance& inst,
                               const geometry::PointCloud& cloud, dataset::Split split) {
  dataset::ObjectRecord rec;
  rec.id = inst.id;
  rec.category = inst.category_name;
  rec.part_names = inst.part_names;
  rec.split = split;
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    rec.points.push_back({cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z()});
    rec.normals.push_back({cloud.normals[i].x(), cloud.normals[i].y(), cloud.normals[i].z()});
    rec.labels.push_back(cloud.labels[i]);
  }
  return rec;
}

}  // namespace

absl::StatusOr<GenerateConfig> SizePreset(const std::string& size) {
  GenerateConfig c;
  c.size = size;
  if (size == "tiny") {
    c.categories = {"mug", "knife", "teapot", "hammer", "bottle", "frying_pan"};
    c.train_objects = 1;
    c.test_objects = 1;
    c.synth.grasps_per_object = 6;
  } else if (size == "small") {
    c.train_objects = 8;
    c.test_objects = 3;
    c.synth.grasps_per_object = 24;
  } else if (size == "full") {
    c.train_objects = 24;
    c.test_objects = 7;
    c.synth.grasps_per_object = 32;
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat("unknown size '", size, "' (tiny, small or full)"));
  }
  return c;
}

std::vector<int> PickInstances(const std::string& category, int train, int test) {
  std::vector<int> out;
  int have_train = 0, have_test = 0;
  for (int i = 0; have_train < train || have_test < test; ++i) {
    if (objects::IsTestInstance(category, i)) {
      if (have_test < test) {
        out.push_back(i);
        ++have_test;
      }
    } else if (have_train < train) {
      out.push_back(i);
      ++have_train;
    }
  }
  return out;
}

std::string FormatFilterShares(const FilterCounts& t) {
  return absl::StrFormat(
      "%d candidates; placed %.1f %%; penetration <= 5 mm %.1f %%; >= 3 links within 4 mm "
      "%.1f %%; opposition %.1f %%; physics %.1f %%; kept %d (%.1f %%)",
      t.candidates, Share(t.placed, t.candidates), Share(t.pass_penetration, t.candidates),
      Share(t.pass_contact, t.candidates), Share(t.pass_opposition, t.candidates),
      Share(t.pass_physics, t.candidates), t.kept,
      Share(t.kept, t.candidates));
}

absl::StatusOr<dataset::Dataset> GenerateDataset(const GenerateConfig& config,
                                                 GenerateReport* report) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::vector<std::string> categories = config.categories;
  if (categories.empty()) {
    for (const auto& c : ontology::Categories()) categories.push_back(c.name);
  }
  dataset::Dataset ds;
  FilterCounts total;
  for (const std::string& category : categories) {
    const auto cat_start = Clock::now();
    FilterCounts cat_counts;
    int cat_grasps = 0;
    for (int index : PickInstances(category, config.train_objects, config.test_objects)) {
      absl::StatusOr<objects::ObjectInstance> inst =
          objects::MakeInstance(category, index, config.seed);
      if (!inst.ok()) return inst.status();
      const uint64_t object_seed = objects::InstanceSeed(category, index, config.seed);
      const geometry::PointCloud cloud = objects::SampleObjectPoints(
          *inst, dataset::kDefaultPointsPerObject, object_seed ^ 0xC1u);
      ds.objects.push_back(ToRecord(*inst, cloud,
                                    objects::IsTestInstance(category, index)
                                        ? dataset::Split::kTest
                                        : dataset::Split::kTrain));
      SynthResult r = SynthesizeGrasps(*inst, cloud, config.synth, object_seed ^ 0x6Au);
      cat_counts.Add(r.counts);
      cat_grasps += static_cast<int>(r.grasps.size());
      for (auto& g : r.grasps) ds.grasps.push_back(std::move(g));
    }
    total.Add(cat_counts);
    if (config.progress) {
      const double secs = std::chrono::duration<double>(Clock::now() - cat_start).count();
      config.progress(absl::StrFormat("%-14s %4d grasps from %5d candidates (%.1f %% kept) in "
                                      "%6.1f s",
                                      category, cat_grasps, cat_counts.candidates,
                                      Share(cat_counts.kept, cat_counts.candidates), secs));
    }
  }

  BuildOptions build;
  build.seed = config.seed;
  const BuildReport built = BuildInstructions(&ds, build);

  const SynthConfig& synth = config.synth;
  nlohmann::json gen = {
      {"tool", "negrasp-gen-dataset"},
      {"size", config.size},
      {"categories", categories},
      {"train_objects_per_category", config.train_objects},
      {"test_objects_per_category", config.test_objects},
      {"grasps_per_object", synth.grasps_per_object},
      {"points_per_object", dataset::kDefaultPointsPerObject},
      {"synthesis",
       {{"method", "approach-and-close-until-contact"},
        {"candidates_per_grasp", synth.candidates_per_grasp},
        {"max_penetration_m", synth.max_penetration_m},
        {"min_contact_links", synth.min_contact_links},
        {"contact_threshold_m", synth.contact_threshold_m},
        {"min_opposition", synth.min_opposition},
        {"clearance_m", synth.clearance_m},
        {"physics", synth.physics ? "on" : "off"}}},
      {"filters",
       {{"candidates", total.candidates},
        {"placed", total.placed},
        {"pass_penetration", total.pass_penetration},
        {"pass_contact", total.pass_contact},
        {"pass_opposition", total.pass_opposition},
        {"pass_physics", total.pass_physics},
        {"kept", total.kept}}},
      {"neggrasp",
       {{"contested_parts", built.contested_parts},
        {"cases", built.cases},
        {"accepted_train", built.train.accepted},
        {"accepted_test", built.test.accepted},
        {"dropped", built.train.dropped + built.test.dropped},
        {"rejected_filter", built.train.rejected_filter + built.test.rejected_filter},
        {"rejected_similar", built.train.rejected_similar + built.test.rejected_similar},
        {"rejected_cap", built.train.rejected_cap + built.test.rejected_cap}}},
  };
  ds.manifest.generator_json = gen.dump();
  ds.manifest.seed = config.seed;
  ds.manifest.split = "object-level (common/objects IsTestInstance)";
  if (report != nullptr) {
    report->filters = total;
    report->build = built;
    report->seconds = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return ds;
}

}  // namespace negrasp::gen_dataset
