// negrasp-gen-dataset: builds the synthetic grasp dataset (objects, grasps, positive and
// NegGrasp instructions) or prints the paper's statistics for one.
//
//   negrasp-gen-dataset --size tiny|small|full --out DIR [--seed S]
//                       [--train N] [--test N] [--grasps N] [--opposition X]
//                       [--physics on|off]
//   (--opposition X keeps only grasps with two contact normals n_i · n_j < −X;
//    --physics on, the default, keeps only grasps that pass the ODE stability test of
//    common/physics, DexGraspNet's protocol, and then defaults to --clearance-mm 2
//    --opposition 0.5; --physics off defaults to 0 and 0 and reproduces data/tiny, data/small)
//   negrasp-gen-dataset --validate-existing DIR [--out REPORT.json] [--every N] [--batch N]
//                       [--criterion contact|displacement] [--compare-full-length on|off]
//                       [--rest-exit on|off]
//   (--compare-full-length on also runs each pose with the early exits off and counts the
//    verdicts they change, with the CPU of both arms; --rest-exit on adds the opt-in, not
//    exact, at-rest exit of common/physics/protocol.h)
//   --candidates N (generation): candidates tried per wanted grasp (default 8; the physics
//                       filter keeps few on some categories, so raise it to fill them)
//   --clearance-mm X (generation): links aim X mm off the surface (SynthConfig::clearance_m)
//   --physics-penetration-mm X (both modes): the protocol's initial-penetration gate, default 1
//                       (regenerates each object's mesh and runs the physics test on its
//                       grasps: stable share per category, per-pose time, reasons)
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
#include <unistd.h>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "common/dataset/dataset.h"
#include "nlohmann/json.hpp"
#include "tools/gen_dataset/dataset_stats.h"
#include "tools/gen_dataset/generate.h"
#include "tools/gen_dataset/physics_check.h"
#include "tools/gen_dataset/real_data.h"

namespace {

int Usage() {
  std::cerr << "usage: negrasp-gen-dataset --size tiny|small|full --out DIR [--seed S]\n"
               "                           [--train N] [--test N] [--grasps N]\n"
               "                           [--opposition X] [--physics on|off] "
               "[--clearance-mm X] [--candidates N]\n"
               "                           [--anneal-steps N] [--threads N] "
               "[--save-records DIR]\n"
               "       negrasp-gen-dataset --from-records DIR --out DIR [--threads N]\n"
               "       negrasp-gen-dataset --validate-existing DIR [--out REPORT.json] "
               "[--every N] [--batch N] [--criterion contact|displacement]\n"
               "                           [--compare-full-length on|off] [--rest-exit on|off]\n"
               "       (both: [--physics-penetration-mm X], default 1 = the protocol)\n"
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
  float opposition = -1.f;
  std::string validate, criterion = "contact";
  bool physics_on = true;
  bool compare_full_length = false;
  bool rest_exit = false;
  int every = 1, batch = 1;
  // < 0: the default, which depends on --physics (below).
  float clearance_mm = -1.f;
  int candidates = -1;  // candidates tried per wanted grasp (SynthConfig, default 8)
  int anneal_steps = 0, threads = 1;
  std::string save_records, from_records;
  double penetration_mm = 1000 * physics::kPenetrationThreshold_m;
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
    } else if (a == "--physics") {
      if (v != "on" && v != "off") return Usage();
      physics_on = v == "on";
    } else if (a == "--compare-full-length") {
      if (v != "on" && v != "off") return Usage();
      compare_full_length = v == "on";
    } else if (a == "--rest-exit") {
      if (v != "on" && v != "off") return Usage();
      rest_exit = v == "on";
    } else if (a == "--validate-existing") {
      validate = v;
    } else if (a == "--every") {
      every = std::atoi(v.c_str());
    } else if (a == "--batch") {
      batch = std::atoi(v.c_str());
    } else if (a == "--candidates") {
      candidates = std::atoi(v.c_str());
    } else if (a == "--clearance-mm") {
      clearance_mm = std::strtof(v.c_str(), nullptr);
    } else if (a == "--physics-penetration-mm") {
      penetration_mm = std::strtod(v.c_str(), nullptr);
    } else if (a == "--criterion") {
      if (v != "contact" && v != "displacement") return Usage();
      criterion = v;
    } else if (a == "--grasps") {
      grasps = std::atoi(v.c_str());
    } else if (a == "--anneal-steps") {
      anneal_steps = std::atoi(v.c_str());
    } else if (a == "--threads") {
      threads = std::atoi(v.c_str());
    } else if (a == "--save-records") {
      save_records = v;
    } else if (a == "--from-records") {
      from_records = v;
    } else {
      std::cerr << "unknown flag " << a << "\n";
      return Usage();
    }
  }
  physics::SimConfig sim;
  sim.criterion = criterion == "contact" ? physics::StabilityCriterion::kContact
                                         : physics::StabilityCriterion::kDisplacement;
  sim.penetration_threshold_m = 1e-3 * penetration_mm;
  sim.rest_exit = rest_exit;
  if (!validate.empty()) {
    absl::StatusOr<dataset::Dataset> ds = dataset::Dataset::Load(validate);
    if (!ds.ok()) {
      std::cerr << "cannot load " << validate << ": " << ds.status() << "\n";
      return 1;
    }
    gen_dataset::ValidateOptions opts;
    opts.sim = sim;
    opts.every = every;
    opts.batch = batch;
    opts.compare_full_length = compare_full_length;
    opts.progress = [](const std::string& line) {
      std::fprintf(stderr, "%s\n", line.c_str());
    };
    absl::StatusOr<gen_dataset::ValidationReport> r = gen_dataset::ValidateExisting(*ds, opts);
    if (!r.ok()) {
      std::cerr << "validation failed: " << r.status() << "\n";
      return 1;
    }
    std::printf("%s: %zu grasps, criterion %s\n", validate.c_str(), ds->grasps.size(),
                criterion.c_str());
    std::cout << gen_dataset::FormatValidationReport(*r);
    if (!out.empty()) {
      nlohmann::json j = gen_dataset::ValidationReportJson(*r);
      j["dataset"] = validate;
      j["criterion"] = criterion;
      std::ofstream f(out);
      f << j.dump(2) << "\n";
      if (!f) {
        std::cerr << "cannot write " << out << "\n";
        return 1;
      }
    }
    return 0;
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
    gen["neggrasp"] = gen_dataset::NegGraspJson(b);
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
  if (!from_records.empty()) {
    if (out.empty()) return Usage();
    absl::StatusOr<dataset::Dataset> ds = gen_dataset::RebuildFromRecords(from_records, threads);
    if (!ds.ok()) {
      std::cerr << "rebuild from " << from_records << " failed: " << ds.status() << "\n";
      return 1;
    }
    if (absl::Status s = ds->Save(out); !s.ok()) {
      std::cerr << "save " << out << ": " << s << "\n";
      return 1;
    }
    std::printf("rebuilt %s from %s: %zu objects, %zu grasps, %zu positives, %zu negated\n",
                out.c_str(), from_records.c_str(), ds->objects.size(), ds->grasps.size(),
                ds->positives.size(), ds->neggrasp.size());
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
  // With the physics filter on, aim 2 mm off the surface (touching grasps sit >= 1 mm deep in
  // FCL terms and all fail the 1 mm gate) and pre-filter on opposition 0.5 (on data/tiny-sized
  // runs 44 % of opposed grasps were stable against 3 % of the rest, README): both save ODE
  // calls. With it off, the defaults reproduce data/tiny and data/small.
  if (clearance_mm < 0.f) clearance_mm = physics_on ? 2.f : 0.f;
  if (opposition < 0.f) opposition = physics_on ? 0.5f : 0.f;
  config->synth.min_opposition = opposition;
  config->synth.clearance_m = 1e-3f * clearance_mm;
  if (candidates > 0) config->synth.candidates_per_grasp = candidates;
  if (anneal_steps < 0 || threads < 1) return Usage();
  config->synth.anneal_steps = anneal_steps;
  config->threads = threads;
  // One physics filter (and its statistics) per worker: the filters are single-threaded.
  std::vector<gen_dataset::PhysicsStats> worker_stats(threads);
  if (physics_on) {
    config->synth.physics = gen_dataset::MakeOdePhysicsFilter(sim, &worker_stats[0]);
    for (int w = 0; w < threads && threads > 1; ++w) {
      config->worker_physics.push_back(gen_dataset::MakeOdePhysicsFilter(sim, &worker_stats[w]));
    }
  }
  config->progress = [](const std::string& line) {
    // The progress bar rewrites one terminal line; category summaries get their own.
    const bool bar = !line.empty() && line[0] == '[';
    if (bar && isatty(fileno(stderr))) {
      std::fprintf(stderr, "\r%s", line.c_str());
    } else if (!bar) {
      std::printf("%s\n", line.c_str());
      std::fflush(stdout);
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
  };
  gen_dataset::GenerateReport report;
  absl::StatusOr<dataset::Dataset> ds = gen_dataset::GenerateDataset(*config, &report);
  if (!ds.ok()) {
    std::cerr << "generation failed: " << ds.status() << "\n";
    return 1;
  }
  gen_dataset::PhysicsStats physics_stats;
  for (const gen_dataset::PhysicsStats& w : worker_stats) physics_stats.Add(w);
  if (physics_on) {
    nlohmann::json gen = nlohmann::json::parse(ds->manifest.generator_json, nullptr, false);
    if (gen.is_object()) {
      nlohmann::json p = gen_dataset::PhysicsStatsJson(physics_stats);
      p["validator"] = "common/physics ODE, DexGraspNet protocol";
      p["criterion"] = criterion;
      p["penetration_threshold_m"] = sim.penetration_threshold_m;
      gen["physics"] = p;
      ds->manifest.generator_json = gen.dump();
    }
  }
  if (absl::Status s = ds->Save(out); !s.ok()) {
    std::cerr << "save " << out << ": " << s << "\n";
    return 1;
  }
  if (!save_records.empty()) {
    if (absl::Status s = gen_dataset::SaveRecords(*ds, save_records); !s.ok()) {
      std::cerr << "save records " << save_records << ": " << s << "\n";
      return 1;
    }
  }
  const auto& b = report.build;
  std::printf("\nfilters: %s\n", gen_dataset::FormatFilterShares(report.filters).c_str());
  std::printf("neggrasp: %d contested parts, %d cases, %d train + %d test accepted, %d dropped, "
              "%d filter / %d similarity rejections\n",
              b.contested_parts, b.cases, b.train.accepted, b.test.accepted,
              b.train.dropped + b.test.dropped, b.train.rejected_filter + b.test.rejected_filter,
              b.train.rejected_similar + b.test.rejected_similar);
  if (physics_on) {
    const gen_dataset::PhysicsStats& p = physics_stats;
    std::printf("physics: %lld poses validated, %lld stable (%.1f %%), %lld errors; per pose wall "
                "mean %.1f ms median %.1f ms, CPU mean %.1f ms median %.1f ms; %.1f s wall in "
                "ODE\n",
                static_cast<long long>(p.calls), static_cast<long long>(p.stable),
                p.calls > 0 ? 100.0 * p.stable / p.calls : 0.0,
                static_cast<long long>(p.errors),
                p.calls > 0 ? 1e3 * p.wall_s / p.calls : 0.0, 1e3 * gen_dataset::Median(p.wall_per_pose_s),
                p.calls > 0 ? 1e3 * p.cpu_s / p.calls : 0.0, 1e3 * gen_dataset::Median(p.cpu_per_pose_s),
                p.wall_s);
    for (const auto& [k, v] : p.reasons) {
      std::printf("  unstable: %-22s %lld\n", k.c_str(), static_cast<long long>(v));
    }
  }
  std::printf("wrote %s in %.1f s\n\n", out.c_str(), report.seconds);
  std::cout << gen_dataset::FormatStats(gen_dataset::ComputeStats(*ds));
  return 0;
}
