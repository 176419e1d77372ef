#include "tools/gen_dataset/generate.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/synchronization/mutex.h"
#include "common/objects/objects.h"
#include "common/ontology/ontology.h"
#include "common/status/status_macros.h"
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
      "%d candidates; placed %.1f %%; energy %.1f %%; penetration <= 5 mm %.1f %%; >= 3 links "
      "within 4 mm %.1f %%; opposition %.1f %%; physics %.1f %%; kept %d (%.1f %%)",
      t.candidates, Share(t.placed, t.candidates), Share(t.pass_energy, t.candidates),
      Share(t.pass_penetration, t.candidates), Share(t.pass_contact, t.candidates),
      Share(t.pass_opposition, t.candidates), Share(t.pass_physics, t.candidates), t.kept,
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
  const int threads = std::max(1, config.threads);
  if (threads > 1 && config.synth.physics &&
      static_cast<int>(config.worker_physics.size()) != threads) {
    return absl::InvalidArgumentError(absl::StrCat("threads = ", threads,
                                                   " needs one physics "
                                                   "filter per worker, got ",
                                                   config.worker_physics.size()));
  }
  struct Job {
    int category = 0;
    int index = 0;
    dataset::ObjectRecord object;
    SynthResult synth;
    absl::Status status;
  };
  std::vector<Job> jobs;
  for (size_t c = 0; c < categories.size(); ++c) {
    for (int index : PickInstances(categories[c], config.train_objects, config.test_objects)) {
      Job& job = jobs.emplace_back();
      job.category = static_cast<int>(c);
      job.index = index;
    }
  }
  std::map<std::string, std::vector<const dataset::GraspRecord*>> records;
  if (config.grasp_records != nullptr) {
    for (const dataset::GraspRecord& g : *config.grasp_records) records[g.object_id].push_back(&g);
  }

  std::atomic<size_t> next{0}, done{0};
  absl::Mutex progress_mu;  // config.progress is called by one worker at a time
  auto work = [&](int worker) {
    SynthConfig synth = config.synth;
    if (threads > 1 && synth.physics) synth.physics = config.worker_physics[worker];
    for (size_t j = next++; j < jobs.size(); j = next++) {
      Job& job = jobs[j];
      const std::string& category = categories[job.category];
      absl::StatusOr<objects::ObjectInstance> inst =
          objects::MakeInstance(category, job.index, config.seed);
      if (!inst.ok()) {
        job.status = inst.status();
        continue;
      }
      const uint64_t object_seed = objects::InstanceSeed(category, job.index, config.seed);
      const geometry::PointCloud cloud =
          objects::SampleObjectPoints(*inst, dataset::kDefaultPointsPerObject, object_seed ^ 0xC1u);
      job.object = ToRecord(*inst, cloud,
                            objects::IsTestInstance(category, job.index) ? dataset::Split::kTest
                                                                         : dataset::Split::kTrain);
      if (config.grasp_records != nullptr) {
        auto it = records.find(inst->id);
        if (it != records.end()) {
          for (const dataset::GraspRecord* g : it->second) job.synth.grasps.push_back(*g);
        }
      } else {
        job.synth = SynthesizeGrasps(*inst, cloud, synth, object_seed ^ 0x6Au);
      }
      const size_t finished = ++done;
      if (config.progress) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        const double eta = elapsed / finished * (jobs.size() - finished);
        constexpr int kBarWidth = 30;
        const int filled = static_cast<int>(kBarWidth * finished / jobs.size());
        absl::MutexLock lock(&progress_mu);
        config.progress(absl::StrFormat(
            "[%s%s] %zu/%zu objects, %.0f s elapsed, ETA %.0f s", std::string(filled, '#'),
            std::string(kBarWidth - filled, '.'), finished, jobs.size(), elapsed, eta));
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();

  dataset::Dataset ds;
  FilterCounts total;
  std::vector<CategoryReport> category_reports(categories.size());
  std::vector<std::vector<double>> penetration_mm(categories.size());
  std::vector<int64_t> contact_links(categories.size(), 0);
  for (size_t c = 0; c < categories.size(); ++c) {
    category_reports[c].category = categories[c];
    category_reports[c].min_grasps_per_object = std::numeric_limits<int>::max();
  }
  for (Job& job : jobs) {
    if (!job.status.ok()) return job.status;
    CategoryReport& cat = category_reports[job.category];
    cat.filters.Add(job.synth.counts);
    cat.min_grasps_per_object =
        std::min(cat.min_grasps_per_object, static_cast<int>(job.synth.grasps.size()));
    if (config.grasp_records != nullptr) records.erase(job.object.id);
    ds.objects.push_back(std::move(job.object));
    for (auto& g : job.synth.grasps) {
      penetration_mm[job.category].push_back(1e3 * g.penetration_m);
      contact_links[job.category] += ContactRecorder::NumContactLinks(g);
      ds.grasps.push_back(std::move(g));
    }
  }
  if (!records.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("grasp records name ", records.size(),
                                                   " objects this config does not generate, e.g. '",
                                                   records.begin()->first, "'"));
  }
  for (size_t c = 0; c < categories.size(); ++c) {
    CategoryReport& cat = category_reports[c];
    std::vector<double>& pen = penetration_mm[c];
    std::sort(pen.begin(), pen.end());
    if (!pen.empty()) {
      auto at = [&](double q) { return pen[static_cast<size_t>(q * (pen.size() - 1))]; };
      cat.penetration_p50_mm = at(0.5);
      cat.penetration_p90_mm = at(0.9);
      cat.penetration_max_mm = pen.back();
      cat.mean_contact_links = static_cast<double>(contact_links[c]) / pen.size();
    }
    if (cat.min_grasps_per_object == std::numeric_limits<int>::max()) cat.min_grasps_per_object = 0;
    total.Add(cat.filters);
    if (config.progress && config.grasp_records == nullptr) {
      config.progress(absl::StrFormat(
          "%-14s %5d candidates, energy %5.1f %%, physics %5.1f %% of validated, kept %4d "
          "(%.1f %%, >= %d per object); penetration p50 %.2f p90 %.2f max %.2f mm; %.1f "
          "contact links",
          cat.category, cat.filters.candidates,
          Share(cat.filters.pass_energy, cat.filters.candidates),
          Share(cat.filters.pass_physics, cat.filters.pass_opposition), cat.filters.kept,
          Share(cat.filters.kept, cat.filters.candidates), cat.min_grasps_per_object,
          cat.penetration_p50_mm, cat.penetration_p90_mm, cat.penetration_max_mm,
          cat.mean_contact_links));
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
       {{"method", synth.anneal_steps > 0
                       ? "dexgraspnet-energy-annealing from approach-and-close poses"
                       : "approach-and-close-until-contact"},
        {"candidates_per_grasp", synth.candidates_per_grasp},
        {"max_penetration_m", synth.max_penetration_m},
        {"min_contact_links", synth.min_contact_links},
        {"contact_threshold_m", synth.contact_threshold_m},
        {"min_opposition", synth.min_opposition},
        {"clearance_m", synth.clearance_m},
        {"anneal_steps", synth.anneal_steps},
        {"physics", synth.physics ? "on" : "off"}}},
      {"filters",
       {{"candidates", total.candidates},
        {"placed", total.placed},
        {"pass_energy", total.pass_energy},
        {"pass_dexgraspnet_thresholds", total.pass_dexgraspnet_thresholds},
        {"pass_penetration", total.pass_penetration},
        {"pass_contact", total.pass_contact},
        {"pass_opposition", total.pass_opposition},
        {"pass_physics", total.pass_physics},
        {"kept", total.kept}}},
      {"neggrasp", NegGraspJson(built)},
  };
  if (synth.anneal_steps > 0) {
    nlohmann::json per_category = nlohmann::json::array();
    for (const CategoryReport& c : category_reports) {
      per_category.push_back(
          {{"category", c.category},
           {"candidates", c.filters.candidates},
           {"pass_energy", c.filters.pass_energy},
           {"pass_dexgraspnet_thresholds", c.filters.pass_dexgraspnet_thresholds},
           {"validated", c.filters.pass_opposition},
           {"stable", c.filters.pass_physics},
           {"kept", c.filters.kept},
           {"min_grasps_per_object", c.min_grasps_per_object},
           {"penetration_p50_mm", c.penetration_p50_mm},
           {"penetration_p90_mm", c.penetration_p90_mm},
           {"penetration_max_mm", c.penetration_max_mm},
           {"mean_contact_links", c.mean_contact_links}});
    }
    gen["per_category"] = per_category;
  }
  ds.manifest.generator_json = gen.dump();
  ds.manifest.seed = config.seed;
  ds.manifest.split = "object-level (common/objects IsTestInstance)";
  if (report != nullptr) {
    report->filters = total;
    report->categories = category_reports;
    report->build = built;
    report->seconds = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return ds;
}

nlohmann::json NegGraspJson(const BuildReport& b) {
  return {{"contested_parts", b.contested_parts},
          {"cases", b.cases},
          {"accepted_train", b.train.accepted},
          {"accepted_test", b.test.accepted},
          {"dropped", b.train.dropped + b.test.dropped},
          {"rejected_filter", b.train.rejected_filter + b.test.rejected_filter},
          {"rejected_similar", b.train.rejected_similar + b.test.rejected_similar},
          {"rejected_cap", b.train.rejected_cap + b.test.rejected_cap}};
}

absl::Status SaveRecords(const dataset::Dataset& ds, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    return absl::PermissionDeniedError(absl::StrCat("cannot create ", dir, ": ", ec.message()));
  }
  const nlohmann::json generator =
      nlohmann::json::parse(ds.manifest.generator_json, nullptr, false);
  if (!generator.is_object()) return absl::InvalidArgumentError("generator_json is not an object");
  RETURN_IF_ERROR(dataset::SaveGraspRecords(dir + "/grasps.bin", ds.grasps));
  const nlohmann::json records = {
      {"seed", ds.manifest.seed}, {"split", ds.manifest.split}, {"generator", generator}};
  std::ofstream f(dir + "/records.json");
  f << records.dump(2) << "\n";
  if (!f) return absl::PermissionDeniedError(absl::StrCat("cannot write ", dir, "/records.json"));
  return absl::OkStatus();
}

absl::StatusOr<dataset::Dataset> BuildFromGraspRecords(
    const nlohmann::json& records, const std::vector<dataset::GraspRecord>& grasps, int threads,
    GenerateReport* report) {
  GenerateConfig config;
  try {
    const nlohmann::json& gen = records.at("generator");
    config.size = gen.at("size").get<std::string>();
    config.categories = gen.at("categories").get<std::vector<std::string>>();
    config.train_objects = gen.at("train_objects_per_category").get<int>();
    config.test_objects = gen.at("test_objects_per_category").get<int>();
    config.seed = records.at("seed").get<uint64_t>();
  } catch (const nlohmann::json::exception& e) {
    return absl::DataLossError(absl::StrCat("records.json: ", e.what()));
  }
  config.threads = threads;
  config.grasp_records = &grasps;
  ASSIGN_OR_RETURN(dataset::Dataset ds, GenerateDataset(config, report));
  ds.manifest.generator_json = records["generator"].dump();
  ds.manifest.split = records.value("split", ds.manifest.split);
  return ds;
}

absl::StatusOr<dataset::Dataset> RebuildFromRecords(const std::string& dir, int threads) {
  std::ifstream f(dir + "/records.json");
  if (!f) return absl::NotFoundError(absl::StrCat("cannot read ", dir, "/records.json"));
  const nlohmann::json records = nlohmann::json::parse(f, nullptr, false);
  if (!records.is_object()) {
    return absl::DataLossError(absl::StrCat(dir, "/records.json: invalid JSON"));
  }
  ASSIGN_OR_RETURN(std::vector<dataset::GraspRecord> grasps,
                   dataset::LoadGraspRecords(dir + "/grasps.bin"));
  GenerateReport report;
  absl::StatusOr<dataset::Dataset> ds = BuildFromGraspRecords(records, grasps, threads, &report);
  if (!ds.ok()) {
    return absl::Status(ds.status().code(), absl::StrCat(dir, "/", ds.status().message()));
  }
  // The instructions are rebuilt from the same grasps and seed, so their statistics must match
  // the synthesis run's; a mismatch means the code that mines or writes them changed.
  const nlohmann::json& stored = records["generator"]["neggrasp"];
  const nlohmann::json rebuilt = NegGraspJson(report.build);
  if (stored != rebuilt) {
    return absl::FailedPreconditionError(absl::StrCat(
        "NegGrasp mined from the records differs from the synthesis run (stored ", stored.dump(),
        ", rebuilt ", rebuilt.dump(), "): regenerate the records with this code"));
  }
  return ds;
}

}  // namespace negrasp::gen_dataset
