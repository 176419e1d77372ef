#include "tools/gen_dataset/physics_check.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/hand/pose_layout.h"
#include "common/objects/objects.h"
#include "common/status/status_macros.h"
#include "tools/gen_dataset/generate.h"

namespace negrasp::gen_dataset {
namespace {

// Process CPU seconds, all threads (the validator's workers included): the machine is shared,
// so wall time alone misleads.
double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double Share(int64_t part, int64_t whole) {
  return whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

double Mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// The instability classes of one unstable pose (PoseResult.reason is free text with numbers;
// these are its stable keys).
std::vector<std::string> ReasonClasses(const physics::PoseResult& r,
                                       const physics::SimConfig& config) {
  std::vector<std::string> out;
  if (r.max_penetration_m >= config.penetration_threshold_m) {
    out.push_back(absl::StrFormat("penetration >= %.0f mm", 1000 * config.penetration_threshold_m));
  }
  auto add = [&out](const std::string& key) {
    if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
  };
  for (const physics::DirectionResult& d : r.directions) {
    if (d.held) continue;
    const std::string& f = d.failure;
    if (f.rfind("lost contact", 0) == 0) {
      add("lost contact");
    } else if (f.rfind("moved", 0) == 0) {
      add(absl::StrFormat("moved > %.0f cm", 100 * config.displacement_threshold_m));
    } else if (f.find("ejected") != std::string::npos) {
      add("ejected");
    } else if (f.find("diverged") != std::string::npos) {
      add("diverged");
    } else {
      add(f.empty() ? "other" : f);
    }
  }
  if (out.empty()) out.push_back("other");
  return out;
}

// The pose as it will be stored (GraspRecord::pose is float): validating the double pose left
// 7.8 % of data/small-physics's kept grasps unstable when re-validated from the file (marginal
// grasps holding in five of six directions), so the verdict is taken on the stored value.
physics::GraspPose ToPose(const double* pose28) {
  physics::GraspPose p;
  for (int k = 0; k < hand::kPoseDim; ++k) {
    p[k] = static_cast<double>(static_cast<float>(pose28[k]));
  }
  return p;
}

}  // namespace

void PhysicsStats::Record(const std::vector<physics::PoseResult>& results,
                          const physics::SimConfig& config, double wall, double cpu) {
  if (results.empty()) return;
  wall_s += wall;
  cpu_s += cpu;
  const double n = static_cast<double>(results.size());
  for (const physics::PoseResult& r : results) {
    ++calls;
    wall_per_pose_s.push_back(wall / n);
    penetration_m.push_back(r.max_penetration_m);
    cpu_per_pose_s.push_back(cpu / n);
    if (r.stable) {
      ++stable;
      continue;
    }
    ++unstable;
    ++unstable_by_directions_held[std::clamp(r.directions_held, 0, physics::kNumDirections)];
    if (r.directions_held == physics::kNumDirections) ++only_penetration;
    for (const std::string& c : ReasonClasses(r, config)) ++reasons[c];
  }
}

void PhysicsStats::Add(const PhysicsStats& o) {
  calls += o.calls;
  stable += o.stable;
  unstable += o.unstable;
  errors += o.errors;
  wall_s += o.wall_s;
  cpu_s += o.cpu_s;
  wall_per_pose_s.insert(wall_per_pose_s.end(), o.wall_per_pose_s.begin(), o.wall_per_pose_s.end());
  cpu_per_pose_s.insert(cpu_per_pose_s.end(), o.cpu_per_pose_s.begin(), o.cpu_per_pose_s.end());
  penetration_m.insert(penetration_m.end(), o.penetration_m.begin(), o.penetration_m.end());
  for (const auto& [k, v] : o.reasons) reasons[k] += v;
  for (size_t i = 0; i < unstable_by_directions_held.size(); ++i) {
    unstable_by_directions_held[i] += o.unstable_by_directions_held[i];
  }
  only_penetration += o.only_penetration;
}

PhysicsFilter MakeOdePhysicsFilter(const physics::SimConfig& config, PhysicsStats* stats) {
  return [config, stats](const objects::ObjectInstance& object, const double* pose28) -> int {
    const physics::GraspPose pose = ToPose(pose28);
    const double cpu0 = ProcessCpuSeconds();
    const auto wall0 = std::chrono::steady_clock::now();
    absl::StatusOr<std::vector<physics::PoseResult>> results =
        physics::ValidateGrasps(object.mesh, {pose}, config);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = ProcessCpuSeconds() - cpu0;
    if (!results.ok() || results->size() != 1) {
      if (stats != nullptr) ++stats->errors;
      return -1;
    }
    if (stats != nullptr) stats->Record(*results, config, wall, cpu);
    return (*results)[0].stable ? 1 : 0;
  };
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double hi = v[mid];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + mid));
}

absl::StatusOr<ValidationReport> ValidateExisting(const dataset::Dataset& ds,
                                                  const ValidateOptions& options) {
  if (options.every < 1) return absl::InvalidArgumentError("every must be >= 1");
  if (options.batch < 1 || options.batch > physics::kMaxPosesPerCall) {
    return absl::InvalidArgumentError(
        absl::StrCat("batch must be in [1, ", physics::kMaxPosesPerCall, "]"));
  }
  const auto start = std::chrono::steady_clock::now();
  ValidationReport report;
  report.seed = ds.manifest.seed;
  report.every = options.every;
  report.batch = options.batch;
  report.opposition_threshold = options.opposition_threshold;
  report.penetration_threshold_m = options.sim.penetration_threshold_m;
  report.verdicts.assign(ds.grasps.size(), ValidationReport::kNotValidated);

  // Grasps of each object, in dataset order, restricted to the deterministic subset.
  std::map<std::string, std::vector<size_t>> by_object;
  for (size_t g = 0; g < ds.grasps.size(); g += options.every) {
    by_object[ds.grasps[g].object_id].push_back(g);
  }
  for (const dataset::ObjectRecord& obj : ds.objects) {
    CategoryValidation& cat = report.categories[obj.category];
    ++cat.objects;
    const auto it = by_object.find(obj.id);
    if (it == by_object.end()) continue;
    // "<category>_<4-digit index>" (objects::InstanceId).
    const std::string prefix = obj.category + "_";
    if (obj.id.size() != prefix.size() + 4 || obj.id.compare(0, prefix.size(), prefix) != 0 ||
        obj.id.find_first_not_of("0123456789", prefix.size()) != std::string::npos) {
      return absl::InvalidArgumentError(
          absl::StrCat("object id '", obj.id, "' is not <category>_<4-digit index>"));
    }
    const int index = std::atoi(obj.id.c_str() + prefix.size());
    absl::StatusOr<objects::ObjectInstance> inst =
        objects::MakeInstance(obj.category, index, ds.manifest.seed);
    if (!inst.ok()) return inst.status();
    // The regenerated object must be the one the grasps were made on: same id, same surface
    // sample (generate.cc draws it with the instance seed ^ 0xC1).
    bool same = inst->id == obj.id && inst->part_names == obj.part_names;
    if (same) {
      const geometry::PointCloud cloud = objects::SampleObjectPoints(
          *inst, static_cast<int>(obj.points.size()),
          objects::InstanceSeed(obj.category, index, ds.manifest.seed) ^ 0xC1u);
      same = cloud.points.size() == obj.points.size();
      for (size_t i = 0; same && i < obj.points.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
          if (std::abs(cloud.points[i][k] - obj.points[i][k]) > 1e-5f) same = false;
        }
      }
    }
    if (!same) {
      ++cat.objects_mismatched;
      continue;
    }

    // The stored cloud, for the opposition of each grasp's contacts.
    geometry::PointCloud stored;
    stored.part_names = obj.part_names;
    for (size_t i = 0; i < obj.points.size(); ++i) {
      stored.points.emplace_back(obj.points[i][0], obj.points[i][1], obj.points[i][2]);
      stored.normals.emplace_back(obj.normals[i][0], obj.normals[i][1], obj.normals[i][2]);
      stored.labels.push_back(obj.labels[i]);
    }
    const ContactRecorder recorder(stored);

    const std::vector<size_t>& grasps = it->second;
    for (size_t first = 0; first < grasps.size(); first += options.batch) {
      const size_t last = std::min(grasps.size(), first + options.batch);
      std::vector<physics::GraspPose> poses;
      for (size_t j = first; j < last; ++j) {
        physics::GraspPose p;
        for (int k = 0; k < hand::kPoseDim; ++k) p[k] = ds.grasps[grasps[j]].pose[k];
        poses.push_back(p);
      }
      const double cpu0 = ProcessCpuSeconds();
      const auto wall0 = std::chrono::steady_clock::now();
      absl::StatusOr<std::vector<physics::PoseResult>> results =
          physics::ValidateGrasps(inst->mesh, poses, options.sim);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      const double cpu = ProcessCpuSeconds() - cpu0;
      if (!results.ok()) {
        cat.stats.errors += static_cast<int64_t>(poses.size());
        for (size_t j = first; j < last; ++j) report.verdicts[grasps[j]] = ValidationReport::kError;
        continue;
      }
      cat.stats.Record(*results, options.sim, wall, cpu);
      for (size_t j = first; j < last; ++j) {
        report.verdicts[grasps[j]] =
            (*results)[j - first].stable ? ValidationReport::kStable : ValidationReport::kUnstable;
      }
      if (options.compare_full_length) {
        physics::SimConfig full = options.sim;
        full.early_exit = false;
        const double full_cpu0 = ProcessCpuSeconds();
        absl::StatusOr<std::vector<physics::PoseResult>> full_results =
            physics::ValidateGrasps(inst->mesh, poses, full);
        report.full_length.full_length_cpu_s += ProcessCpuSeconds() - full_cpu0;
        if (!full_results.ok()) return full_results.status();  // the same input passed above
        report.full_length.configured_cpu_s += cpu;
        for (size_t j = 0; j < poses.size(); ++j) {
          const physics::PoseResult& a = (*results)[j];
          const physics::PoseResult& b = (*full_results)[j];
          ++report.full_length.poses;
          report.full_length.stable_only_configured += a.stable && !b.stable ? 1 : 0;
          report.full_length.stable_only_full_length += !a.stable && b.stable ? 1 : 0;
          for (int d = 0; d < physics::kNumDirections; ++d) {
            report.full_length.direction_flips +=
                a.directions[d].held != b.directions[d].held ? 1 : 0;
          }
        }
      }
      for (size_t j = first; j < last; ++j) {
        if (ContactOpposition(ds.grasps[grasps[j]], stored, recorder.tree()) >=
            options.opposition_threshold) {
          ++cat.opposed;
          const physics::PoseResult& pr = (*results)[j - first];
          cat.opposed_stable += pr.stable ? 1 : 0;
          cat.opposed_held6 += pr.directions_held == physics::kNumDirections ? 1 : 0;
        }
      }
    }
    if (options.progress) {
      options.progress(absl::StrFormat("%s: %d grasps validated (%s so far: %d / %d stable)",
                                       obj.id, grasps.size(), obj.category, cat.stats.stable,
                                       cat.stats.calls));
    }
  }
  for (const auto& [name, cat] : report.categories) {
    report.total.objects += cat.objects;
    report.total.objects_mismatched += cat.objects_mismatched;
    report.total.stats.Add(cat.stats);
    report.total.opposed += cat.opposed;
    report.total.opposed_stable += cat.opposed_stable;
    report.total.opposed_held6 += cat.opposed_held6;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

namespace {

std::string Row(const std::string& name, const CategoryValidation& c) {
  const PhysicsStats& s = c.stats;
  const int64_t not_opposed = s.calls - c.opposed;
  const int64_t not_opposed_stable = s.stable - c.opposed_stable;
  const int64_t held6 = s.stable + s.only_penetration;
  return absl::StrFormat(
      "%-14s %7d %7d %7.1f %% %7.1f %% %7d %7.1f %% %7.1f %% %7.1f %% %7.1f %% %5d\n", name,
      s.calls, s.stable, Share(s.stable, s.calls), Share(held6, s.calls), c.opposed,
      Share(c.opposed_stable, c.opposed), Share(not_opposed_stable, not_opposed),
      Share(c.opposed_held6, c.opposed), Share(held6 - c.opposed_held6, not_opposed),
      c.objects_mismatched);
}

}  // namespace

std::string FormatValidationReport(const ValidationReport& r) {
  std::string out = absl::StrFormat(
      "physics check of existing grasps (seed %d, every %d grasp(s), %d pose(s) per call)\n"
      "stable = DexGraspNet contact criterion incl. the 1 mm penetration gate; "
      "'held 6' = all six directions held (ignoring the gate); opp = opposition >= %.2f\n\n",
      r.seed, r.every, r.batch, r.opposition_threshold);
  absl::StrAppendFormat(&out, "%-14s %7s %7s %9s %9s %7s %9s %9s %9s %9s %5s\n", "category",
                        "grasps", "stable", "share", "held 6", "opp", "opp st.", "!opp st.",
                        "opp h6", "!opp h6", "mism");
  for (const auto& [name, cat] : r.categories) out += Row(name, cat);
  out += Row("ALL", r.total);
  const PhysicsStats& s = r.total.stats;
  absl::StrAppendFormat(&out,
                        "\nper pose: wall mean %.1f ms, median %.1f ms; CPU mean %.1f ms, "
                        "median %.1f ms; validator errors %d; run %.1f s wall\n",
                        1e3 * Mean(s.wall_per_pose_s), 1e3 * Median(s.wall_per_pose_s),
                        1e3 * Mean(s.cpu_per_pose_s), 1e3 * Median(s.cpu_per_pose_s), s.errors,
                        r.seconds);
  {
    std::vector<double> pen = s.penetration_m;
    std::sort(pen.begin(), pen.end());
    auto q = [&pen](double f) {
      return pen.empty() ? 0.0 : 1e3 * pen[static_cast<size_t>(f * (pen.size() - 1))];
    };
    int64_t below = 0;
    for (double p : pen) below += p < r.penetration_threshold_m ? 1 : 0;
    absl::StrAppendFormat(&out,
                          "initial penetration (FCL): p10 %.2f mm, median %.2f mm, p90 %.2f mm; "
                          "below the %.1f mm gate %.1f %%\n",
                          q(0.1), q(0.5), q(0.9), 1e3 * r.penetration_threshold_m,
                          Share(below, static_cast<int64_t>(pen.size())));
  }
  out += "reasons (unstable poses; one pose may count in several):\n";
  for (const auto& [k, v] : s.reasons) {
    absl::StrAppendFormat(&out, "  %-22s %6d (%.1f %% of unstable)\n", k, v, Share(v, s.unstable));
  }
  out += "unstable poses by gravity directions held:";
  for (size_t i = 0; i < s.unstable_by_directions_held.size(); ++i) {
    absl::StrAppendFormat(&out, " %d:%d", i, s.unstable_by_directions_held[i]);
  }
  out += "\n";
  const FullLengthComparison& f = r.full_length;
  if (f.poses > 0) {
    absl::StrAppendFormat(
        &out,
        "against full-length runs (early exits off), %d poses: stable only with the exits %d, "
        "stable only at full length %d, directions whose verdict differs %d; CPU %.1f ms per "
        "pose with the exits, %.1f ms at full length (ratio %.3f)\n",
        f.poses, f.stable_only_configured, f.stable_only_full_length, f.direction_flips,
        1e3 * f.configured_cpu_s / f.poses, 1e3 * f.full_length_cpu_s / f.poses,
        f.full_length_cpu_s > 0 ? f.configured_cpu_s / f.full_length_cpu_s : 0.0);
  }
  return out;
}

nlohmann::json PhysicsStatsJson(const PhysicsStats& s) {
  nlohmann::json reasons = nlohmann::json::object();
  for (const auto& [k, v] : s.reasons) reasons[k] = v;
  return {{"poses", s.calls},
          {"stable", s.stable},
          {"unstable", s.unstable},
          {"errors", s.errors},
          {"stable_share", s.calls > 0 ? static_cast<double>(s.stable) / s.calls : 0.0},
          {"only_penetration_gate", s.only_penetration},
          {"wall_s", s.wall_s},
          {"cpu_s", s.cpu_s},
          {"wall_per_pose_mean_s", Mean(s.wall_per_pose_s)},
          {"wall_per_pose_median_s", Median(s.wall_per_pose_s)},
          {"cpu_per_pose_mean_s", Mean(s.cpu_per_pose_s)},
          {"cpu_per_pose_median_s", Median(s.cpu_per_pose_s)},
          {"penetration_median_m", Median(s.penetration_m)},
          {"reasons", reasons},
          {"unstable_by_directions_held", s.unstable_by_directions_held}};
}

nlohmann::json ValidationReportJson(const ValidationReport& r) {
  auto cat_json = [](const CategoryValidation& c) {
    nlohmann::json j = PhysicsStatsJson(c.stats);
    j["objects"] = c.objects;
    j["objects_mismatched"] = c.objects_mismatched;
    j["opposed"] = c.opposed;
    j["opposed_stable"] = c.opposed_stable;
    j["opposed_held6"] = c.opposed_held6;
    return j;
  };
  nlohmann::json cats = nlohmann::json::object();
  for (const auto& [name, c] : r.categories) cats[name] = cat_json(c);
  return {{"seed", r.seed},
          {"every", r.every},
          {"batch", r.batch},
          {"opposition_threshold", r.opposition_threshold},
          {"penetration_threshold_m", r.penetration_threshold_m},
          {"seconds", r.seconds},
          {"total", cat_json(r.total)},
          {"full_length",
           {{"poses", r.full_length.poses},
            {"stable_only_configured", r.full_length.stable_only_configured},
            {"stable_only_full_length", r.full_length.stable_only_full_length},
            {"direction_flips", r.full_length.direction_flips},
            {"configured_cpu_s", r.full_length.configured_cpu_s},
            {"full_length_cpu_s", r.full_length.full_length_cpu_s}}},
          {"categories", cats}};
}

absl::StatusOr<RevalidationResult> RevalidateRecords(const std::string& dir,
                                                     const std::string& out_dir,
                                                     const ValidateOptions& options, int threads) {
  ASSIGN_OR_RETURN(dataset::Dataset ds, RebuildFromRecords(dir, threads));
  ValidateOptions every_grasp = options;
  every_grasp.every = 1;
  RevalidationResult out;
  ASSIGN_OR_RETURN(out.report, ValidateExisting(ds, every_grasp));
  if (out.report.total.objects_mismatched > 0) {
    return absl::FailedPreconditionError(
        absl::StrCat(out.report.total.objects_mismatched, " objects of ", dir,
                     " regenerate differently from their records: synthesise the records again"));
  }
  std::vector<dataset::GraspRecord> kept;
  for (size_t g = 0; g < ds.grasps.size(); ++g) {
    const ValidationReport::Verdict v = out.report.verdicts[g];
    if (v != ValidationReport::kStable && v != ValidationReport::kUnstable) {
      return absl::FailedPreconditionError(
          absl::StrCat("grasp ", g, " of ", dir, " could not be validated"));
    }
    if (v == ValidationReport::kStable) kept.push_back(ds.grasps[g]);
  }
  out.kept = static_cast<int64_t>(kept.size());
  out.dropped = static_cast<int64_t>(ds.grasps.size()) - out.kept;
  // Every grasp was validated without error (above), so the report's per-category calls and
  // unstable counts are the validated and dropped grasps.
  nlohmann::json per_category = nlohmann::json::object();
  for (const auto& [name, cat] : out.report.categories) {
    if (cat.stats.calls == 0) continue;
    per_category[name] = {{"validated", cat.stats.calls}, {"dropped", cat.stats.unstable}};
  }

  nlohmann::json records = {{"seed", ds.manifest.seed},
                            {"split", ds.manifest.split},
                            {"generator", nlohmann::json::parse(ds.manifest.generator_json)}};
  GenerateReport report;
  ASSIGN_OR_RETURN(dataset::Dataset rebuilt,
                   BuildFromGraspRecords(records, kept, threads, &report));
  nlohmann::json& generator = records["generator"];
  out.neggrasp = NegGraspJson(report.build);
  generator["neggrasp"] = out.neggrasp;
  const physics::SimConfig& sim = options.sim;
  generator["revalidation"] = {
      {"validator", "common/physics ODE, DexGraspNet protocol"},
      {"early_exit", sim.early_exit},
      {"rest_exit", sim.rest_exit},
      {"penetration_threshold_m", sim.penetration_threshold_m},
      {"validated", static_cast<int64_t>(ds.grasps.size())},
      {"kept", out.kept},
      {"dropped", out.dropped},
      {"per_category", per_category},
      {"note",
       "filters and per_category above describe the synthesis run; these records keep only its "
       "grasps that are stable under this protocol"}};
  rebuilt.manifest.generator_json = generator.dump();
  RETURN_IF_ERROR(SaveRecords(rebuilt, out_dir));
  return out;
}

}  // namespace negrasp::gen_dataset
