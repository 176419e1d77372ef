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

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "common/dataset/dataset.h"
#include "nlohmann/json.hpp"
#include "tools/gen_dataset/dataset_stats.h"
#include "tools/gen_dataset/generate.h"
#include "tools/gen_dataset/physics_check.h"
#include "tools/gen_dataset/real_data.h"

namespace {

using namespace negrasp;

int Usage() {
  std::cerr << "usage: negrasp-gen-dataset --size tiny|small|full --out DIR [--seed S]\n"
               "                           [--train N] [--test N] [--grasps N] [--categories a,b]\n"
               "                           [--opposition X] [--physics on|off] "
               "[--clearance-mm X] [--candidates N]\n"
               "                           [--anneal-steps N] [--threads N] "
               "[--save-records DIR]\n"
               "       negrasp-gen-dataset --from-records DIR --out DIR [--threads N]\n"
               "       negrasp-gen-dataset --revalidate-records DIR --save-records DIR2 "
               "[--threads N]\n"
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

// The command line; each mode reads the flags it takes.
struct Options {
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
  // < 0: the default, which depends on --physics (MakeGenerateConfig).
  float clearance_mm = -1.f;
  int candidates = -1;  // candidates tried per wanted grasp (SynthConfig, default 8)
  int anneal_steps = 0, threads = 1;
  std::string save_records, from_records, revalidate;
  std::string categories;  // comma-separated; empty = the size's categories
  double penetration_mm = 1000 * physics::kPenetrationThreshold_m;
};

enum class FlagResult { kSet, kBadValue, kUnknown };

// Flag `a` with value `v` into *o.
FlagResult SetFlag(const std::string& a, const std::string& v, Options* o) {
  const std::map<std::string, std::string*> text = {{"--size", &o->size_name},
                                                    {"--out", &o->out},
                                                    {"--stats", &o->stats},
                                                    {"--rebuild-instructions", &o->rebuild},
                                                    {"--convert-oakbase", &o->oakbase},
                                                    {"--test-ids", &o->test_ids_file},
                                                    {"--validate-existing", &o->validate},
                                                    {"--save-records", &o->save_records},
                                                    {"--from-records", &o->from_records},
                                                    {"--revalidate-records", &o->revalidate},
                                                    {"--categories", &o->categories}};
  const std::map<std::string, int*> ints = {{"--train", &o->train},
                                            {"--test", &o->test},
                                            {"--every", &o->every},
                                            {"--batch", &o->batch},
                                            {"--candidates", &o->candidates},
                                            {"--grasps", &o->grasps},
                                            {"--anneal-steps", &o->anneal_steps},
                                            {"--threads", &o->threads}};
  const std::map<std::string, bool*> on_off = {{"--physics", &o->physics_on},
                                               {"--compare-full-length", &o->compare_full_length},
                                               {"--rest-exit", &o->rest_exit}};
  if (auto it = text.find(a); it != text.end()) {
    *it->second = v;
  } else if (auto it = ints.find(a); it != ints.end()) {
    *it->second = std::atoi(v.c_str());
  } else if (auto it = on_off.find(a); it != on_off.end()) {
    if (v != "on" && v != "off") return FlagResult::kBadValue;
    *it->second = v == "on";
  } else if (a == "--seed") {
    o->seed = std::strtoull(v.c_str(), nullptr, 10);
  } else if (a == "--dexgys") {
    o->dexgys.push_back(v);
  } else if (a == "--opposition") {
    o->opposition = std::strtof(v.c_str(), nullptr);
  } else if (a == "--clearance-mm") {
    o->clearance_mm = std::strtof(v.c_str(), nullptr);
  } else if (a == "--physics-penetration-mm") {
    o->penetration_mm = std::strtod(v.c_str(), nullptr);
  } else if (a == "--criterion") {
    if (v != "contact" && v != "displacement") return FlagResult::kBadValue;
    o->criterion = v;
  } else {
    return FlagResult::kUnknown;
  }
  return FlagResult::kSet;
}

// Every flag into *o (each takes a value). Returns 0, or the usage exit code.
int ParseArgs(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::cerr << a << " needs a value\n";
      return Usage();
    }
    const std::string v = argv[++i];
    const FlagResult set = SetFlag(a, v, o);
    if (set == FlagResult::kBadValue) return Usage();
    if (set == FlagResult::kUnknown) {
      std::cerr << "unknown flag " << a << "\n";
      return Usage();
    }
  }
  return 0;
}

physics::SimConfig SimFromFlags(const Options& o) {
  physics::SimConfig sim;
  sim.criterion = o.criterion == "contact" ? physics::StabilityCriterion::kContact
                                           : physics::StabilityCriterion::kDisplacement;
  sim.penetration_threshold_m = 1e-3 * o.penetration_mm;
  sim.rest_exit = o.rest_exit;
  return sim;
}

// --validate-existing: the physics test on a dataset's grasps, with --out its JSON report.
int ValidateExistingMode(const Options& o, const physics::SimConfig& sim) {
  absl::StatusOr<dataset::Dataset> ds = dataset::Dataset::Load(o.validate);
  if (!ds.ok()) {
    std::cerr << "cannot load " << o.validate << ": " << ds.status() << "\n";
    return 1;
  }
  gen_dataset::ValidateOptions opts;
  opts.sim = sim;
  opts.every = o.every;
  opts.batch = o.batch;
  opts.compare_full_length = o.compare_full_length;
  opts.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  absl::StatusOr<gen_dataset::ValidationReport> r = gen_dataset::ValidateExisting(*ds, opts);
  if (!r.ok()) {
    std::cerr << "validation failed: " << r.status() << "\n";
    return 1;
  }
  std::printf("%s: %zu grasps, criterion %s\n", o.validate.c_str(), ds->grasps.size(),
              o.criterion.c_str());
  std::cout << gen_dataset::FormatValidationReport(*r);
  if (!o.out.empty()) {
    nlohmann::json j = gen_dataset::ValidationReportJson(*r);
    j["dataset"] = o.validate;
    j["criterion"] = o.criterion;
    std::ofstream f(o.out);
    f << j.dump(2) << "\n";
    if (!f) {
      std::cerr << "cannot write " << o.out << "\n";
      return 1;
    }
  }
  return 0;
}

// --stats: the paper's statistics of a dataset.
int StatsMode(const Options& o) {
  absl::StatusOr<dataset::Dataset> ds = dataset::Dataset::Load(o.stats);
  if (!ds.ok()) {
    std::cerr << "cannot load " << o.stats << ": " << ds.status() << "\n";
    return 1;
  }
  std::cout << gen_dataset::FormatStats(gen_dataset::ComputeStats(*ds));
  return 0;
}

// --convert-oakbase: real OakInk objects and DexGYSNet grasps, NegGrasp on top.
int ConvertMode(const Options& o) {
  if (o.out.empty()) return Usage();
  std::vector<std::string> test_ids;
  if (!o.test_ids_file.empty()) {
    std::ifstream in(o.test_ids_file);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) test_ids.push_back(line);
    }
  }
  gen_dataset::RealDataReport report;
  absl::StatusOr<dataset::Dataset> ds =
      gen_dataset::ConvertRealData(o.oakbase, o.dexgys, test_ids, o.seed, &report);
  if (!ds.ok()) {
    std::cerr << "conversion failed: " << ds.status() << "\n";
    return 1;
  }
  if (absl::Status s = ds->Save(o.out); !s.ok()) {
    std::cerr << "save " << o.out << ": " << s << "\n";
    return 1;
  }
  std::printf(
      "%d objects (%d categories skipped), %d DexGYSNet grasps (%d with unknown "
      "objects skipped)\n\n",
      report.objects, report.skipped_categories, report.dexgys.grasps,
      report.dexgys.skipped_unknown_object);
  std::cout << gen_dataset::FormatStats(gen_dataset::ComputeStats(*ds));
  return 0;
}

// --rebuild-instructions: the objects and grasps kept, positives and NegGrasp written anew.
int RebuildInstructionsMode(const Options& o) {
  absl::StatusOr<dataset::Dataset> ds = dataset::Dataset::Load(o.rebuild);
  if (!ds.ok()) {
    std::cerr << "cannot load " << o.rebuild << ": " << ds.status() << "\n";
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
  const std::string target = o.out.empty() ? o.rebuild : o.out;
  if (absl::Status s = ds->Save(target); !s.ok()) {
    std::cerr << "save " << target << ": " << s << "\n";
    return 1;
  }
  std::cout << gen_dataset::FormatStats(gen_dataset::ComputeStats(*ds));
  return 0;
}

// --from-records: the dataset rebuilt from --save-records output.
int FromRecordsMode(const Options& o) {
  if (o.out.empty()) return Usage();
  absl::StatusOr<dataset::Dataset> ds = gen_dataset::RebuildFromRecords(o.from_records, o.threads);
  if (!ds.ok()) {
    std::cerr << "rebuild from " << o.from_records << " failed: " << ds.status() << "\n";
    return 1;
  }
  if (absl::Status s = ds->Save(o.out); !s.ok()) {
    std::cerr << "save " << o.out << ": " << s << "\n";
    return 1;
  }
  std::printf("rebuilt %s from %s: %zu objects, %zu grasps, %zu positives, %zu negated\n",
              o.out.c_str(), o.from_records.c_str(), ds->objects.size(), ds->grasps.size(),
              ds->positives.size(), ds->neggrasp.size());
  return 0;
}

// --revalidate-records: the records' grasps under today's protocol, the stable ones rewritten.
int RevalidateRecordsMode(const Options& o, const physics::SimConfig& sim) {
  if (o.save_records.empty()) return Usage();
  gen_dataset::ValidateOptions opts;
  opts.sim = sim;
  opts.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  absl::StatusOr<gen_dataset::RevalidationResult> r =
      gen_dataset::RevalidateRecords(o.revalidate, o.save_records, opts, o.threads);
  if (!r.ok()) {
    std::cerr << "revalidation of " << o.revalidate << " failed: " << r.status() << "\n";
    return 1;
  }
  std::cout << gen_dataset::FormatValidationReport(r->report);
  std::printf("%s -> %s: %lld grasps kept, %lld dropped; NegGrasp %s\n", o.revalidate.c_str(),
              o.save_records.c_str(), static_cast<long long>(r->kept),
              static_cast<long long>(r->dropped), r->neggrasp.dump().c_str());
  return 0;
}

// The progress bar rewrites one terminal line; category summaries get their own.
void PrintProgress(const std::string& line) {
  const bool bar = !line.empty() && line[0] == '[';
  if (bar && isatty(fileno(stderr))) {
    std::fprintf(stderr, "\r%s", line.c_str());
  } else if (!bar) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

// The synthesis config of --size and the flags over it, with one physics filter (and its
// statistics in *worker_stats) per worker: the filters are single-threaded. nullopt: usage.
std::optional<gen_dataset::GenerateConfig> MakeGenerateConfig(
    const Options& o, const physics::SimConfig& sim,
    std::vector<gen_dataset::PhysicsStats>* worker_stats) {
  absl::StatusOr<gen_dataset::GenerateConfig> config = gen_dataset::SizePreset(o.size_name);
  if (!config.ok()) {
    std::cerr << config.status() << "\n";
    return std::nullopt;
  }
  config->seed = o.seed;
  if (o.train >= 0) config->train_objects = o.train;
  if (o.test >= 0) config->test_objects = o.test;
  if (o.grasps > 0) config->synth.grasps_per_object = o.grasps;
  if (!o.categories.empty()) {
    config->categories = absl::StrSplit(o.categories, ',', absl::SkipEmpty());
  }
  // With the physics filter on, aim 2 mm off the surface (touching grasps sit >= 1 mm deep in
  // FCL terms and all fail the 1 mm gate) and pre-filter on opposition 0.5 (on data/tiny-sized
  // runs 44 % of opposed grasps were stable against 3 % of the rest, README): both save ODE
  // calls. With it off, the defaults reproduce data/tiny and data/small.
  const float clearance_mm = o.clearance_mm < 0.f ? (o.physics_on ? 2.f : 0.f) : o.clearance_mm;
  config->synth.min_opposition = o.opposition < 0.f ? (o.physics_on ? 0.5f : 0.f) : o.opposition;
  config->synth.clearance_m = 1e-3f * clearance_mm;
  if (o.candidates > 0) config->synth.candidates_per_grasp = o.candidates;
  if (o.anneal_steps < 0 || o.threads < 1) return std::nullopt;
  config->synth.anneal_steps = o.anneal_steps;
  config->threads = o.threads;
  worker_stats->resize(o.threads);
  if (o.physics_on) {
    config->synth.physics = gen_dataset::MakeOdePhysicsFilter(sim, &(*worker_stats)[0]);
    for (int w = 0; w < o.threads && o.threads > 1; ++w) {
      config->worker_physics.push_back(gen_dataset::MakeOdePhysicsFilter(sim, &(*worker_stats)[w]));
    }
  }
  config->progress = PrintProgress;
  return *std::move(config);
}

// The physics filter's statistics into the manifest's generator record.
void RecordPhysics(const gen_dataset::PhysicsStats& physics_stats, const std::string& criterion,
                   const physics::SimConfig& sim, dataset::Dataset* ds) {
  nlohmann::json gen = nlohmann::json::parse(ds->manifest.generator_json, nullptr, false);
  if (!gen.is_object()) return;
  nlohmann::json p = gen_dataset::PhysicsStatsJson(physics_stats);
  p["validator"] = "common/physics ODE, DexGraspNet protocol";
  p["criterion"] = criterion;
  p["penetration_threshold_m"] = sim.penetration_threshold_m;
  gen["physics"] = p;
  ds->manifest.generator_json = gen.dump();
}

// What the synthesis filtered and built; the physics line when the filter ran (physics set).
void PrintGenerateReport(const gen_dataset::GenerateReport& report,
                         const gen_dataset::PhysicsStats* physics) {
  const auto& b = report.build;
  std::printf("\nfilters: %s\n", gen_dataset::FormatFilterShares(report.filters).c_str());
  std::printf(
      "neggrasp: %d contested parts, %d cases, %d train + %d test accepted, %d dropped, "
      "%d filter / %d similarity rejections\n",
      b.contested_parts, b.cases, b.train.accepted, b.test.accepted,
      b.train.dropped + b.test.dropped, b.train.rejected_filter + b.test.rejected_filter,
      b.train.rejected_similar + b.test.rejected_similar);
  if (physics == nullptr) return;
  const gen_dataset::PhysicsStats& p = *physics;
  std::printf(
      "physics: %lld poses validated, %lld stable (%.1f %%), %lld errors; per pose wall "
      "mean %.1f ms median %.1f ms, CPU mean %.1f ms median %.1f ms; %.1f s wall in "
      "ODE\n",
      static_cast<long long>(p.calls), static_cast<long long>(p.stable),
      p.calls > 0 ? 100.0 * p.stable / p.calls : 0.0, static_cast<long long>(p.errors),
      p.calls > 0 ? 1e3 * p.wall_s / p.calls : 0.0, 1e3 * gen_dataset::Median(p.wall_per_pose_s),
      p.calls > 0 ? 1e3 * p.cpu_s / p.calls : 0.0, 1e3 * gen_dataset::Median(p.cpu_per_pose_s),
      p.wall_s);
  for (const auto& [k, v] : p.reasons) {
    std::printf("  unstable: %-22s %lld\n", k.c_str(), static_cast<long long>(v));
  }
}

// --size: the synthetic dataset, saved to --out (and its records to --save-records).
int GenerateMode(const Options& o, const physics::SimConfig& sim) {
  if (o.size_name.empty() || o.out.empty()) return Usage();
  std::vector<gen_dataset::PhysicsStats> worker_stats;
  std::optional<gen_dataset::GenerateConfig> config = MakeGenerateConfig(o, sim, &worker_stats);
  if (!config) return Usage();
  gen_dataset::GenerateReport report;
  absl::StatusOr<dataset::Dataset> ds = gen_dataset::GenerateDataset(*config, &report);
  if (!ds.ok()) {
    std::cerr << "generation failed: " << ds.status() << "\n";
    return 1;
  }
  gen_dataset::PhysicsStats physics_stats;
  for (const gen_dataset::PhysicsStats& w : worker_stats) physics_stats.Add(w);
  if (o.physics_on) RecordPhysics(physics_stats, o.criterion, sim, &*ds);
  if (absl::Status s = ds->Save(o.out); !s.ok()) {
    std::cerr << "save " << o.out << ": " << s << "\n";
    return 1;
  }
  if (!o.save_records.empty()) {
    if (absl::Status s = gen_dataset::SaveRecords(*ds, o.save_records); !s.ok()) {
      std::cerr << "save records " << o.save_records << ": " << s << "\n";
      return 1;
    }
  }
  PrintGenerateReport(report, o.physics_on ? &physics_stats : nullptr);
  std::printf("wrote %s in %.1f s\n\n", o.out.c_str(), report.seconds);
  std::cout << gen_dataset::FormatStats(gen_dataset::ComputeStats(*ds));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int rc = ParseArgs(argc, argv, &o); rc != 0) return rc;
  const physics::SimConfig sim = SimFromFlags(o);
  if (!o.validate.empty()) return ValidateExistingMode(o, sim);
  if (!o.stats.empty()) return StatsMode(o);
  if (!o.oakbase.empty()) return ConvertMode(o);
  if (!o.rebuild.empty()) return RebuildInstructionsMode(o);
  if (!o.from_records.empty()) return FromRecordsMode(o);
  if (!o.revalidate.empty()) return RevalidateRecordsMode(o, sim);
  return GenerateMode(o, sim);
}
