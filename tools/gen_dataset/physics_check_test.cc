#include "tools/gen_dataset/physics_check.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/hand/pose_layout.h"
#include "common/objects/objects.h"
#include "common/physics/testing/grasp_fixtures.h"
#include "common/testing/source_dir.h"
#include "tools/gen_dataset/generate.h"

namespace negrasp::gen_dataset {
namespace {

using physics::testing::CylinderGrasp;

TEST(OdePhysicsFilter, KeepsTheHeldGraspAndRejectsTheOneMovedAway) {
  const CylinderGrasp g = physics::testing::PowerGraspOnCylinder(0.03, 0.16);
  objects::ObjectInstance cylinder;
  cylinder.id = "cylinder";
  cylinder.mesh = g.object;
  PhysicsStats stats;
  const PhysicsFilter filter = MakeOdePhysicsFilter(physics::SimConfig{}, &stats);
  EXPECT_EQ(filter(cylinder, g.pose.data()), 1);
  const physics::GraspPose away = physics::testing::MovedAway(g, 0.05);
  EXPECT_EQ(filter(cylinder, away.data()), 0);
  EXPECT_EQ(stats.calls, 2);
  EXPECT_EQ(stats.stable, 1);
  EXPECT_EQ(stats.unstable, 1);
  // 5 cm clear of the cylinder nothing touches it: it falls away (it can only land on the hand
  // under the gravity direction that points at the palm).
  EXPECT_EQ(stats.reasons["lost contact"], 1);
  EXPECT_EQ(stats.unstable_by_directions_held[physics::kNumDirections], 0);
  ASSERT_EQ(stats.wall_per_pose_s.size(), 2u);
  EXPECT_GT(stats.wall_s, 0.0);
  EXPECT_GT(stats.cpu_s, 0.0);
  // Invalid input (a joint far outside its limits) is "unknown", not a rejection.
  physics::GraspPose bad = g.pose;
  bad[6] = 3.0;
  EXPECT_EQ(filter(cylinder, bad.data()), -1);
  EXPECT_EQ(stats.errors, 1);
}

// SynthesizeGrasps on instance 0 of `category` with the ODE hook; `clearance_m` as in SynthConfig.
void CheckPipeline(const std::string& category, float clearance_m, float min_opposition,
                   PhysicsStats* stats, SynthResult* out) {
  absl::StatusOr<objects::ObjectInstance> mug = objects::MakeInstance(category, 0, 0);
  ASSERT_TRUE(mug.ok()) << mug.status();
  const geometry::PointCloud cloud = objects::SampleObjectPoints(*mug, 2048, 1);
  SynthConfig config;
  config.grasps_per_object = 3;
  config.candidates_per_grasp = 3;
  config.clearance_m = clearance_m;
  config.min_opposition = min_opposition;
  config.physics = MakeOdePhysicsFilter(physics::SimConfig{}, stats);
  const SynthResult r = SynthesizeGrasps(*mug, cloud, config, 5);
  // Every candidate that passed the geometric filters went through ODE, and exactly the ones
  // it did not reject were kept, stamped with its verdict.
  EXPECT_EQ(stats->calls + stats->errors, r.counts.pass_opposition);
  EXPECT_EQ(r.counts.pass_physics, stats->stable + stats->errors);
  EXPECT_EQ(r.counts.kept, r.counts.pass_physics);
  EXPECT_EQ(static_cast<int64_t>(r.grasps.size()), r.counts.kept);
  EXPECT_GT(stats->calls, 0);
  // The verdict holds for the stored (float) pose: re-validating the record agrees.
  for (const dataset::GraspRecord& rec : r.grasps) {
    EXPECT_EQ(rec.stable, 1);
    physics::GraspPose p;
    for (int k = 0; k < hand::kPoseDim; ++k) p[k] = rec.pose[k];
    absl::StatusOr<std::vector<physics::PoseResult>> again =
        physics::ValidateGrasps(mug->mesh, {p});
    ASSERT_TRUE(again.ok());
    EXPECT_TRUE((*again)[0].stable);
  }
  *out = r;
}

TEST(OdePhysicsFilter, InThePipelineOnlyPhysicallyStableGraspsAreKept) {
  // Touching grasps (no clearance) sit >= 1 mm deep in FCL terms: the protocol's gate rejects
  // them, so the hook rejects candidates here.
  PhysicsStats touching;
  SynthResult r;
  CheckPipeline("mug", 0.f, 0.f, &touching, &r);
  EXPECT_GT(touching.unstable, 0);
  EXPECT_GT(touching.reasons["penetration >= 1 mm"], 0);
  // With the physics defaults of the tool (2 mm clearance, opposition 0.5) some are kept (on a
  // flashlight: 35 % of its candidates were kept in data/small-physics).
  PhysicsStats clear;
  CheckPipeline("flashlight", 0.002f, 0.5f, &clear, &r);
  EXPECT_GT(r.counts.kept, 0) << FormatFilterShares(r.counts);
}

TEST(SynthesizeGrasps, ClearanceBringsThePenetrationUnderTheProtocolGate) {
  absl::StatusOr<objects::ObjectInstance> mug = objects::MakeInstance("mug", 0, 0);
  ASSERT_TRUE(mug.ok()) << mug.status();
  const geometry::PointCloud cloud = objects::SampleObjectPoints(*mug, 2048, 1);
  auto median_penetration = [&](float clearance_m) {
    SynthConfig config;
    config.grasps_per_object = 4;
    config.clearance_m = clearance_m;
    const SynthResult r = SynthesizeGrasps(*mug, cloud, config, 9);
    EXPECT_GE(r.grasps.size(), 2u);
    std::vector<physics::GraspPose> poses;
    for (const dataset::GraspRecord& g : r.grasps) {
      physics::GraspPose p;
      for (int k = 0; k < hand::kPoseDim; ++k) p[k] = g.pose[k];
      poses.push_back(p);
    }
    absl::StatusOr<std::vector<physics::PoseResult>> res =
        physics::ValidateGrasps(mug->mesh, poses);
    EXPECT_TRUE(res.ok()) << res.status();
    std::vector<double> pen;
    if (res.ok()) {
      for (const auto& pr : *res) pen.push_back(pr.max_penetration_m);
    }
    return Median(pen);
  };
  const double touching = median_penetration(0.f);
  const double clear = median_penetration(0.002f);
  EXPECT_GT(touching, physics::kPenetrationThreshold_m);
  EXPECT_LT(clear, physics::kPenetrationThreshold_m);
}

// A micro dataset (one mug, a few grasps, no physics filter) plus planted grasps.
dataset::Dataset MicroDataset() {
  GenerateConfig c;
  c.categories = {"mug"};
  c.train_objects = 1;
  c.test_objects = 0;
  c.synth.grasps_per_object = 3;
  c.synth.candidates_per_grasp = 4;
  absl::StatusOr<dataset::Dataset> ds = GenerateDataset(c);
  EXPECT_TRUE(ds.ok()) << ds.status();
  return *std::move(ds);
}

TEST(ValidateExisting, RegeneratesTheMeshAndFindsThePlantedUnstableGrasp) {
  dataset::Dataset ds = MicroDataset();
  ASSERT_FALSE(ds.grasps.empty());
  ASSERT_EQ(ds.objects.size(), 1u);
  // Planted: the first grasp lifted 30 cm off the object (no contact, must fall).
  dataset::GraspRecord lifted = ds.grasps[0];
  lifted.pose[2] += 0.30f;
  ds.grasps.push_back(lifted);
  // Planted: an object whose id does not match its geometry (another instance index).
  dataset::ObjectRecord impostor = ds.objects[0];
  impostor.id = "mug_0005";
  ds.objects.push_back(impostor);
  dataset::GraspRecord on_impostor = ds.grasps[0];
  on_impostor.object_id = impostor.id;
  ds.grasps.push_back(on_impostor);

  ValidateOptions opts;
  absl::StatusOr<ValidationReport> r = ValidateExisting(ds, opts);
  ASSERT_TRUE(r.ok()) << r.status();
  const CategoryValidation& mug = r->categories.at("mug");
  EXPECT_EQ(mug.objects, 2);
  EXPECT_EQ(mug.objects_mismatched, 1);
  // Every grasp of the real object validated; the impostor's grasp skipped.
  EXPECT_EQ(mug.stats.calls, static_cast<int64_t>(ds.grasps.size()) - 1);
  EXPECT_GE(mug.stats.unstable, 1);
  EXPECT_GE(mug.stats.reasons.count("lost contact"), 1u);
  EXPECT_EQ(r->total.stats.calls, mug.stats.calls);
  EXPECT_EQ(mug.stats.wall_per_pose_s.size(), static_cast<size_t>(mug.stats.calls));
  const std::string table = FormatValidationReport(*r);
  EXPECT_NE(table.find("ALL"), std::string::npos) << table;
  const nlohmann::json j = ValidationReportJson(*r);
  EXPECT_EQ(j["total"]["poses"].get<int64_t>(), mug.stats.calls);

  // The same verdicts in one batched call, and a deterministic subset with every = 2.
  opts.batch = 8;
  absl::StatusOr<ValidationReport> batched = ValidateExisting(ds, opts);
  ASSERT_TRUE(batched.ok());
  EXPECT_EQ(batched->total.stats.stable, r->total.stats.stable);
  opts.batch = 1;
  opts.every = 2;
  absl::StatusOr<ValidationReport> half = ValidateExisting(ds, opts);
  ASSERT_TRUE(half.ok());
  EXPECT_LT(half->total.stats.calls, r->total.stats.calls);
  opts.every = 0;
  EXPECT_FALSE(ValidateExisting(ds, opts).ok());
}

TEST(ValidateExisting, CountsTheVerdictsTheEarlyExitsChange) {
  dataset::Dataset ds = MicroDataset();
  ASSERT_FALSE(ds.grasps.empty());
  dataset::GraspRecord lifted = ds.grasps[0];  // falls clear: the exact free-fall exit
  lifted.pose[2] += 0.30f;
  ds.grasps.push_back(lifted);
  ValidateOptions opts;
  opts.compare_full_length = true;
  absl::StatusOr<ValidationReport> r = ValidateExisting(ds, opts);
  ASSERT_TRUE(r.ok()) << r.status();
  const FullLengthComparison& f = r->full_length;
  EXPECT_EQ(f.poses, r->total.stats.calls);
  EXPECT_GT(f.full_length_cpu_s, 0.0);
  // The flips account for the difference between the two arms' stable counts.
  ValidateOptions full = opts;
  full.compare_full_length = false;
  full.sim.early_exit = false;
  absl::StatusOr<ValidationReport> rf = ValidateExisting(ds, full);
  ASSERT_TRUE(rf.ok()) << rf.status();
  EXPECT_EQ(rf->full_length.poses, 0);
  EXPECT_EQ(r->total.stats.stable - f.stable_only_configured + f.stable_only_full_length,
            rf->total.stats.stable);
  const std::string table = FormatValidationReport(*r);
  EXPECT_NE(table.find("against full-length runs"), std::string::npos) << table;
  // Compared with itself, nothing flips.
  full.compare_full_length = true;
  absl::StatusOr<ValidationReport> same = ValidateExisting(ds, full);
  ASSERT_TRUE(same.ok()) << same.status();
  EXPECT_EQ(same->full_length.stable_only_configured + same->full_length.stable_only_full_length +
                same->full_length.direction_flips,
            0);
}

TEST(ValidateExisting, RejectsMalformedIds) {
  dataset::Dataset ds = MicroDataset();
  ASSERT_FALSE(ds.grasps.empty());
  ds.objects[0].id = "mug7";
  for (auto& g : ds.grasps) g.object_id = "mug7";
  EXPECT_FALSE(ValidateExisting(ds, ValidateOptions{}).ok());
}

// The committed data/tiny records brought to today's protocol: the rewritten records are exactly
// the stable grasps, in order, they rebuild (NegGrasp statistics match), and a second pass drops
// nothing.
TEST(RevalidateRecords, KeepsExactlyTheStableGraspsAndIsAFixedPoint) {
  const std::string tiny = negrasp::testing::SourceDir() + "/data/records/tiny";
  const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                     ("negrasp_revalidate_test_" + std::to_string(::getpid()));
  ValidateOptions options;
  absl::StatusOr<RevalidationResult> first =
      RevalidateRecords(tiny, (root / "once").string(), options);
  ASSERT_TRUE(first.ok()) << first.status();
  absl::StatusOr<dataset::Dataset> input = RebuildFromRecords(tiny);
  ASSERT_TRUE(input.ok()) << input.status();
  ASSERT_EQ(first->report.verdicts.size(), input->grasps.size());
  EXPECT_EQ(first->kept + first->dropped, static_cast<int64_t>(input->grasps.size()));
  EXPECT_EQ(first->report.total.stats.calls, static_cast<int64_t>(input->grasps.size()));

  absl::StatusOr<dataset::Dataset> once = RebuildFromRecords((root / "once").string());
  ASSERT_TRUE(once.ok()) << once.status();
  ASSERT_EQ(static_cast<int64_t>(once->grasps.size()), first->kept);
  size_t k = 0;
  for (size_t g = 0; g < input->grasps.size(); ++g) {
    if (first->report.verdicts[g] != ValidationReport::kStable) continue;
    ASSERT_LT(k, once->grasps.size());
    EXPECT_EQ(once->grasps[k].object_id, input->grasps[g].object_id);
    EXPECT_EQ(once->grasps[k].pose, input->grasps[g].pose);
    ++k;
  }
  const nlohmann::json generator = nlohmann::json::parse(once->manifest.generator_json);
  EXPECT_EQ(generator["revalidation"]["kept"], first->kept);
  EXPECT_EQ(generator["revalidation"]["dropped"], first->dropped);
  EXPECT_EQ(generator["neggrasp"], first->neggrasp);

  absl::StatusOr<RevalidationResult> second =
      RevalidateRecords((root / "once").string(), (root / "twice").string(), options);
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_EQ(second->dropped, 0);
  EXPECT_EQ(second->kept, first->kept);

  // Records that name no readable file are an error, and nothing is written.
  EXPECT_FALSE(
      RevalidateRecords((root / "missing").string(), (root / "out").string(), options).ok());
  EXPECT_FALSE(std::filesystem::exists(root / "out"));
  std::filesystem::remove_all(root);
}

TEST(Median, OddAndEven) {
  EXPECT_EQ(Median({}), 0.0);
  EXPECT_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
}

}  // namespace
}  // namespace negrasp::gen_dataset
