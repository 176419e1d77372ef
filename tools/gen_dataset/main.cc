// negrasp-gen-dataset: builds the synthetic grasp dataset (objects, grasps, positive and
// NegGrasp instructions) or prints the paper's statistics for one.
//
//   negrasp-gen-dataset --size tiny|small|full --out DIR [--seed S]
//                       [--train N] [--test N] [--grasps N] [--opposition X]
//   (--opposition X keeps only grasps with two contact normals n_i · n_j < −X; default off)
//   negrasp-gen-dataset --stats DIR
//   negrasp-gen-dataset --convert-oakbase OAKBASE_DIR [--dexgys JSON]... [--test-ids FILE]
//                       --out DIR   (real OakInk objects + DexGYSNet grasps, NegGrasp on top)
//   negrasp-gen-dataset --rebuild-instructions DIR [--out DIR2]   (keeps objects and grasps,
//                       rewrites positives and NegGrasp with the current instruction writers)
//
// Sizes (generate.h): tiny = 6 categories × (1 train + 1 test) objects × 6 grasps (seconds);
// small = all 21 categories × (8 + 3) × 24 (≤ 15 min on one core); full = 21 × (24 + 7) × 32.

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "common/dataset/dataset.h"
#include "nlohmann/json.hpp"
#include "tools/gen_dataset/dataset_stats.h"
#include "tools/gen_dataset/generate.h"
#include "tools/gen_dataset/real_data.h"

namespace {

int Usage() {
  std::cerr << "usage: negrasp-gen-dataset --size tiny|small|full --out DIR [--seed S]\n"
               "                           [--train N] [--test N] [--grasps N]\n"
               "                           [--opposition X]\n"
               "       negrasp-gen-dataset --stats DIR\n"
               "       negrasp-gen-dataset --rebuild-instructions DIR [--out DIR2]\n"
               "       negrasp-gen-dataset --convert-oakbase DIR [--dexgys JSON]... "
               "[--test-ids FILE] --out DIR\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace negrasp;
  std::string size_name, out, stats, rebuild, oakbase, test_ids_file;
  std::vector<std::string> dexgys;
  uint64_t seed = 0;
  int train = -1, test = -1, grasps = -1;
  float opposition = 0.f;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::cerr << a << " needs a value\n";
      return Usage();
    }
    const std::string v = argv[++i];
    if (a == "--size") {
      size_name = v;
    } else if (a == "--out") {
      out = v;
    } else if (a == "--seed") {
      seed = std::strtoull(v.c_str(), nullptr, 10);
    } else if (a == "--stats") {
      stats = v;
    } else if (a == "--rebuild-instructions") {
      rebuild = v;
    } else if (a == "--convert-oakbase") {
      oakbase = v;
    } else if (a == "--dexgys") {
      dexgys.push_back(v);
    } else if (a == "--test-ids") {
      test_ids_file = v;
    } else if (a == "--train") {
      train = std::atoi(v.c_str());
    } else if (a == "--test") {
      test = std::atoi(v.c_str());
    } else if (a == "--opposition") {
      opposition = std::strtof(v.c_str(), nullptr);
    } else if (a == "--grasps") {
      grasps = std::atoi(v.c_str());
    } else {
      std::cerr << "unknown flag " << a << "\n";
      return Usage();
    }
  }
  if (!stats.empty()) {
    absl::StatusOr<dataset::Dataset> ds = dataset::Dataset::Load(stats);
    if (!ds.ok()) {
      std::cerr << "cannot load " << stats << ": " << ds.status() << "\n";
      return 1;
    }
    std::cout << gen_dataset::FormatStats(gen_dataset::ComputeStats(*ds));
    return 0;
  }
  if (!oakbase.empty()) {
    if (out.empty()) return Usage();
    std::vector<std::string> test_ids;
    if (!test_ids_file.empty()) {
      std::ifstream in(test_ids_file);
      for (std::string line; std::getline(in, line);) {
        if (!line.empty()) test_ids.push_back(line);
      }
    }
    gen_dataset::RealDataReport report;
    absl::StatusOr<dataset::Dataset> ds =
        gen_dataset::ConvertRealData(oakbase, dexgys, test_ids, seed, &report);
    if (!ds.ok()) {
      std::cerr << "conversion failed: " << ds.status() << "\n";
      return 1;
    }
    if (absl::Status s = ds->Save(out); !s.ok()) {
      std::cerr << "save " << out << ": " << s << "\n";
      return 1;
    }
    std::printf("%d objects (%d categories skipped), %d DexGYSNet grasps (%d with unknown "
                "objects skipped)\n\n",
                report.objects, report.skipped_categories, report.dexgys.grasps,
                report.dexgys.skipped_unknown_object);
    std::cout << gen_dataset::FormatStats(gen_dataset::ComputeStats(*ds));
    return 0;
  }
  if (!rebuild.empty()) {
    absl::StatusOr<dataset::Dataset> ds = dataset::Dataset::Load(rebuild);
    if (!ds.ok()) {
      std::cerr << "cannot load " << rebuild << ": " << ds.status() << "\n";
      return 1;
    }
    gen_dataset::BuildOptions build;
    build.seed = ds->manifest.seed;
    const gen_dataset::BuildReport b = gen_dataset::BuildInstructions(&*ds, build);
    nlohmann::json gen = nlohmann::json::parse(ds->manifest.generator_json, nullptr, false);
    if (gen.is_discarded() || !gen.is_object()) gen = nlohmann::json::object();
    gen["neggrasp"] = {{"contested_parts", b.contested_parts},
                       {"cases", b.cases},
                       {"accepted_train", b.train.accepted},
                       {"accepted_test", b.test.accepted},
                       {"dropped", b.train.dropped + b.test.dropped},
                       {"rejected_filter", b.train.rejected_filter + b.test.rejected_filter},
                       {"rejected_similar", b.train.rejected_similar + b.test.rejected_similar},
                       {"rejected_cap", b.train.rejected_cap + b.test.rejected_cap}};
    gen["instructions_rebuilt"] = true;
    ds->manifest.generator_json = gen.dump();
    const std::string target = out.empty() ? rebuild : out;
    if (absl::Status s = ds->Save(target); !s.ok()) {
      std::cerr << "save " << target << ": " << s << "\n";
      return 1;
    }
    std::cout << gen_dataset::FormatStats(gen_dataset::ComputeStats(*ds));
    return 0;
  }
  if (size_name.empty() || out.empty()) return Usage();
  absl::StatusOr<gen_dataset::GenerateConfig> config = gen_dataset::SizePreset(size_name);
  if (!config.ok()) {
    std::cerr << config.status() << "\n";
    return Usage();
  }
  config->seed = seed;
  if (train >= 0) config->train_objects = train;
  if (test >= 0) config->test_objects = test;
  if (grasps > 0) config->synth.grasps_per_object = grasps;
  config->synth.min_opposition = opposition;
  config->progress = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  gen_dataset::GenerateReport report;
  absl::StatusOr<dataset::Dataset> ds = gen_dataset::GenerateDataset(*config, &report);
  if (!ds.ok()) {
    std::cerr << "generation failed: " << ds.status() << "\n";
    return 1;
  }
  if (absl::Status s = ds->Save(out); !s.ok()) {
    std::cerr << "save " << out << ": " << s << "\n";
    return 1;
  }
  const auto& b = report.build;
  std::printf("\nfilters: %s\n", gen_dataset::FormatFilterShares(report.filters).c_str());
  std::printf("neggrasp: %d contested parts, %d cases, %d train + %d test accepted, %d dropped, "
              "%d filter / %d similarity rejections\n",
              b.contested_parts, b.cases, b.train.accepted, b.test.accepted,
              b.train.dropped + b.test.dropped, b.train.rejected_filter + b.test.rejected_filter,
              b.train.rejected_similar + b.test.rejected_similar);
  std::printf("wrote %s in %.1f s\n\n", out.c_str(), report.seconds);
  std::cout << gen_dataset::FormatStats(gen_dataset::ComputeStats(*ds));
  return 0;
}
