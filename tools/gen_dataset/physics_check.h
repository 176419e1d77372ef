#pragma once
// The ODE stability test (common/physics, the DexGraspNet Isaac Gym protocol) applied to the
// ground-truth grasps: as the synthesiser's filter hook (SynthConfig::physics) so that only
// grasps that pass are kept, and as an audit of an existing dataset (stable share per category,
// per-pose validation time, reasons for instability), which regenerates each object's mesh from
// its id and the manifest seed.
//
//   PhysicsStats stats;
//   config.synth.physics = MakeOdePhysicsFilter(physics::SimConfig{}, &stats);
//   ... GenerateDataset(config) ...;  stats.calls, stats.stable, stats.wall_s ...
//
//   ASSIGN_OR_RETURN(dataset::Dataset ds, dataset::Dataset::Load("data/small"));
//   ValidateOptions opts;  opts.every = 4;          // every 4th grasp
//   ASSIGN_OR_RETURN(ValidationReport r, ValidateExisting(ds, opts));
//   std::cout << FormatValidationReport(r);
//
// What it is not: the evaluation metric (TSR, tools/eval) nor a validator of its own; every
// verdict comes from physics::ValidateGrasps.
//
// Thread safety: the filter and its stats are for one generating thread.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/dataset/dataset.h"
#include "common/physics/physics_validator.h"
#include "nlohmann/json.hpp"
#include "tools/gen_dataset/grasp_synth.h"

namespace negrasp::gen_dataset {

// Counters of one stream of physics checks.
struct PhysicsStats {
  int64_t calls = 0;   // poses validated.
  int64_t stable = 0;  // verdict 1.
  int64_t unstable = 0;
  int64_t errors = 0;   // validator refused the input (verdict -1, grasp kept as unknown).
  double wall_s = 0.0;  // wall-clock seconds inside the validator, summed over calls.
  double cpu_s = 0.0;   // process CPU seconds (all threads) inside the validator.
  std::vector<double> wall_per_pose_s;  // one entry per pose (call wall / poses in the call).
  std::vector<double> cpu_per_pose_s;
  // Poses per instability class ("penetration >= 1 mm", "lost contact", "moved > 2 cm",
  // "ejected", "diverged"; a pose may count in several) and unstable poses per number of
  // gravity directions held (0..6).
  std::map<std::string, int64_t> reasons;
  std::array<int64_t, physics::kNumDirections + 1> unstable_by_directions_held{};
  // Unstable poses that held in all six directions: failed only the penetration gate.
  int64_t only_penetration = 0;
  // Initial hand-object penetration (FCL, PoseResult.max_penetration_m) of every pose, metres.
  std::vector<double> penetration_m;

  // Adds one validator call of `results.size()` poses that took wall_s / cpu_s.
  void Record(const std::vector<physics::PoseResult>& results, const physics::SimConfig& config,
              double wall_s, double cpu_s);
  void Add(const PhysicsStats& o);
};

// The synthesiser hook: runs physics::ValidateGrasps on object.mesh for the one pose and returns
// 1 stable / 0 unstable / -1 when the validator refuses the input (the grasp is then kept with
// stable = -1, as the hook's contract says). `stats` (may be null) must outlive the filter.
PhysicsFilter MakeOdePhysicsFilter(const physics::SimConfig& config, PhysicsStats* stats);

struct ValidateOptions {
  physics::SimConfig sim;
  int every = 1;  // validate grasps whose index in ds.grasps is a multiple of `every`.
  int batch = 1;  // poses per validator call (1 = like the generation hook), at most 64.
  // Opposition split (grasp_synth.h ContactOpposition): stable share of the grasps above and
  // below this value, to judge the --opposition filter without regenerating.
  float opposition_threshold = 0.5f;
  // Also validate every pose with sim.early_exit off (the full 1.67 s in each direction,
  // interleaved with the configured call) and count the verdicts the exits change
  // (ValidationReport::full_length).
  bool compare_full_length = false;
  // Called after each object with a one-line summary (empty = silent).
  std::function<void(const std::string&)> progress;
};

struct CategoryValidation {
  int64_t objects = 0;
  int64_t objects_mismatched = 0;  // regenerated instance differs: its grasps were skipped.
  PhysicsStats stats;
  // Among the validated grasps: opposition >= threshold, and how many of those were stable.
  int64_t opposed = 0;
  int64_t opposed_stable = 0;
  int64_t opposed_held6 = 0;  // held in all six directions (stable or only the gate failed).
};

// The configured run against the full-length run (ValidateOptions::compare_full_length).
struct FullLengthComparison {
  int64_t poses = 0;
  int64_t stable_only_configured = 0;   // stable as configured, unstable at full length.
  int64_t stable_only_full_length = 0;  // the reverse.
  int64_t direction_flips = 0;          // directions whose `held` differs.
  double configured_cpu_s = 0.0;        // process CPU seconds of each arm.
  double full_length_cpu_s = 0.0;
};

struct ValidationReport {
  uint64_t seed = 0;
  int every = 1;
  int batch = 1;
  float opposition_threshold = 0.5f;
  double penetration_threshold_m = physics::kPenetrationThreshold_m;
  std::map<std::string, CategoryValidation> categories;  // by category name.
  CategoryValidation total;
  FullLengthComparison full_length;  // poses == 0 unless compare_full_length.
  double seconds = 0.0;              // wall-clock of the whole run.
  // Per ds.grasps index: kStable, kUnstable, kError (the validator refused it) or kNotValidated
  // (not an `every`-th grasp, or its object regenerated differently).
  enum Verdict : int8_t { kNotValidated = -2, kError = -1, kUnstable = 0, kStable = 1 };
  std::vector<Verdict> verdicts;
};

// Regenerates each object with objects::MakeInstance(category, index, ds.manifest.seed) from its
// id "<category>_<4-digit index>", checks the id and that the regenerated surface sample equals
// the stored points (else the object's grasps are skipped and counted as mismatched), and runs
// the physics test on the selected grasps. InvalidArgument for a malformed id or options.
absl::StatusOr<ValidationReport> ValidateExisting(const dataset::Dataset& ds,
                                                  const ValidateOptions& options);

// Validates every grasp of the committed records in `dir` (RebuildFromRecords) under `sim` and
// writes to `out_dir` the records of the stable ones, with NegGrasp mined from them again and a
// "revalidation" entry in the generator manifest (the protocol, per-category validated and
// dropped counts). This is how records synthesised under an earlier protocol are brought to the
// current one without synthesising again. FailedPrecondition when an object regenerates
// differently or the validator refuses a grasp (nothing is written then).
struct RevalidationResult {
  ValidationReport report;
  int64_t kept = 0;
  int64_t dropped = 0;
  nlohmann::json neggrasp;  // NegGrasp statistics of the rewritten records.
};
absl::StatusOr<RevalidationResult> RevalidateRecords(const std::string& dir,
                                                     const std::string& out_dir,
                                                     const ValidateOptions& options,
                                                     int threads = 1);

// Median of `v` (0 when empty).
double Median(std::vector<double> v);
// A table: per category grasps, stable share, opposition split; totals; time; reasons.
std::string FormatValidationReport(const ValidationReport& report);
nlohmann::json ValidationReportJson(const ValidationReport& report);
nlohmann::json PhysicsStatsJson(const PhysicsStats& stats);

}  // namespace negrasp::gen_dataset
