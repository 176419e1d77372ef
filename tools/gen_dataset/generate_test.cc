#include "tools/gen_dataset/generate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/instructions/instructions.h"
#include "common/objects/objects.h"

namespace negrasp::gen_dataset {
namespace {

GenerateConfig Micro(uint64_t seed) {
  GenerateConfig c;
  c.categories = {"mug", "knife"};
  c.train_objects = 1;
  c.test_objects = 1;
  c.seed = seed;
  c.synth.grasps_per_object = 4;
  return c;
}

TEST(SynthesizeGrasps, KeptGraspsPassTheFilters) {
  absl::StatusOr<objects::ObjectInstance> mug = objects::MakeInstance("mug", 0, 0);
  ASSERT_TRUE(mug.ok()) << mug.status();
  const geometry::PointCloud cloud = objects::SampleObjectPoints(*mug, 2048, 1);
  SynthConfig config;
  config.grasps_per_object = 6;
  const SynthResult r = SynthesizeGrasps(*mug, cloud, config, 5);
  ASSERT_GE(r.grasps.size(), 3u) << FormatFilterShares(r.counts);
  EXPECT_EQ(r.counts.kept, static_cast<int64_t>(r.grasps.size()));
  const ContactRecorder recorder(cloud);
  for (const dataset::GraspRecord& g : r.grasps) {
    EXPECT_EQ(g.object_id, mug->id);
    EXPECT_LE(g.penetration_m, config.max_penetration_m);
    EXPECT_GE(ContactRecorder::NumContactLinks(g), 3);
    // Slots: occupied first, ordered by link, xyz on a cloud point of the touched part.
    int last_link = -1;
    bool seen_empty = false;
    for (const dataset::ContactSlot& s : g.contacts) {
      if (s.occupied < 0.5f) {
        seen_empty = true;
        EXPECT_EQ(s.link, dataset::kNoLink);
        continue;
      }
      EXPECT_FALSE(seen_empty);
      EXPECT_GT(s.link, last_link);
      last_link = s.link;
      float d = 1.f;
      recorder.tree().Nearest(Eigen::Vector3f(s.xyz[0], s.xyz[1], s.xyz[2]), &d);
      EXPECT_LT(d, 1e-6f);
      EXPECT_GE(g.link_contact_part[s.link], 0);
    }
    for (size_t p = 0; p < g.part_clearance_m.size(); ++p) {
      const bool touched = std::find(g.touched_parts.begin(), g.touched_parts.end(),
                                     static_cast<int>(p)) != g.touched_parts.end();
      EXPECT_EQ(touched, g.part_clearance_m[p] < dataset::kContactThresholdM);
    }
    // Re-measuring the stored pose gives the same record (up to float rounding of the pose).
    double pose[dataset::kPoseDim];
    for (int k = 0; k < dataset::kPoseDim; ++k) pose[k] = g.pose[k];
    const dataset::GraspRecord again = recorder.Measure(pose);
    EXPECT_EQ(again.touched_parts, g.touched_parts);
  }
}

TEST(SynthesizeGrasps, PhysicsHookRejects) {
  absl::StatusOr<objects::ObjectInstance> knife = objects::MakeInstance("knife", 0, 0);
  ASSERT_TRUE(knife.ok());
  const geometry::PointCloud cloud = objects::SampleObjectPoints(*knife, 2048, 1);
  SynthConfig config;
  config.grasps_per_object = 2;
  config.candidates_per_grasp = 3;
  int calls = 0;
  config.physics = [&calls](const objects::ObjectInstance&, const double*) {
    ++calls;
    return 0;
  };
  const SynthResult r = SynthesizeGrasps(*knife, cloud, config, 5);
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_EQ(calls, r.counts.pass_opposition);
  EXPECT_EQ(r.counts.pass_opposition, r.counts.pass_contact);  // the check is off by default
  EXPECT_EQ(r.counts.pass_physics, 0);
}

TEST(SynthesizeGrasps, OppositionFilterKeepsSqueezingGrasps) {
  absl::StatusOr<objects::ObjectInstance> bottle = objects::MakeInstance("bottle", 0, 0);
  ASSERT_TRUE(bottle.ok());
  const geometry::PointCloud cloud = objects::SampleObjectPoints(*bottle, 2048, 1);
  SynthConfig config;
  config.grasps_per_object = 4;
  config.min_opposition = 0.5f;
  const SynthResult r = SynthesizeGrasps(*bottle, cloud, config, 9);
  ASSERT_FALSE(r.grasps.empty()) << FormatFilterShares(r.counts);
  EXPECT_LE(r.counts.pass_opposition, r.counts.pass_contact);
  const ContactRecorder recorder(cloud);
  for (const auto& g : r.grasps) {
    EXPECT_GE(ContactOpposition(g, cloud, recorder.tree()), 0.5f);
  }
}

TEST(GenerateDataset, DeterministicForASeedAndSavable) {
  GenerateReport report;
  absl::StatusOr<dataset::Dataset> a = GenerateDataset(Micro(3), &report);
  ASSERT_TRUE(a.ok()) << a.status();
  absl::StatusOr<dataset::Dataset> b = GenerateDataset(Micro(3));
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(a->objects.size(), 4u);
  ASSERT_EQ(a->grasps.size(), b->grasps.size());
  ASSERT_GT(a->grasps.size(), 8u) << FormatFilterShares(report.filters);
  for (size_t i = 0; i < a->grasps.size(); ++i) EXPECT_EQ(a->grasps[i].pose, b->grasps[i].pose);
  ASSERT_EQ(a->neggrasp.size(), b->neggrasp.size());
  for (size_t i = 0; i < a->neggrasp.size(); ++i) {
    EXPECT_EQ(a->neggrasp[i].text, b->neggrasp[i].text);
  }
  int test_objects = 0;
  for (const auto& o : a->objects) test_objects += o.split == dataset::Split::kTest;
  EXPECT_EQ(test_objects, 2);
  for (const auto& in : a->neggrasp) {
    const auto& o = a->objects[a->ObjectIndex(in.object_id)];
    EXPECT_TRUE(instructions::HasExplicitNegativeNaming(
        in.text, instructions::PartMentions(o.category, in.forbidden_part)));
  }

  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("negrasp_generate_test_" + std::to_string(::getpid())))
                              .string();
  ASSERT_TRUE(a->Save(dir).ok());
  absl::StatusOr<dataset::Dataset> loaded = dataset::Dataset::Load(dir);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->grasps.size(), a->grasps.size());
  EXPECT_NE(loaded->manifest.generator_json.find("approach-and-close"), std::string::npos);

  absl::StatusOr<dataset::Dataset> c = GenerateDataset(Micro(4));
  ASSERT_TRUE(c.ok());
  EXPECT_NE(c->grasps[0].pose, a->grasps[0].pose);
}

// Energy-based synthesis: every kept grasp is an annealed pose that passed the penetration gate
// (estimated depth under the protocol's 1 mm on the synthesiser's clouds) and the geometric
// filters, and the run is a function of its seed.
TEST(SynthesizeGrasps, AnnealedGraspsPassThePenetrationGateAndAreDeterministic) {
  absl::StatusOr<objects::ObjectInstance> mug = objects::MakeInstance("mug", 0, 0);
  ASSERT_TRUE(mug.ok());
  const geometry::PointCloud cloud = objects::SampleObjectPoints(*mug, 2048, 1);
  SynthConfig config;
  config.grasps_per_object = 3;
  config.candidates_per_grasp = 4;
  config.anneal_steps = 100;
  const SynthResult r = SynthesizeGrasps(*mug, cloud, config, 5);
  ASSERT_FALSE(r.grasps.empty()) << FormatFilterShares(r.counts);
  EXPECT_LE(r.counts.pass_energy, r.counts.placed);
  EXPECT_LE(r.counts.pass_penetration, r.counts.pass_energy);
  for (const dataset::GraspRecord& g : r.grasps) {
    EXPECT_LT(g.penetration_m, config.max_penetration_m);
    EXPECT_GE(ContactRecorder::NumContactLinks(g), config.min_contact_links);
  }
  const SynthResult again = SynthesizeGrasps(*mug, cloud, config, 5);
  ASSERT_EQ(again.grasps.size(), r.grasps.size());
  for (size_t i = 0; i < r.grasps.size(); ++i) EXPECT_EQ(again.grasps[i].pose, r.grasps[i].pose);
  // The annealing moved the closed approach poses: the same seed without it keeps other poses.
  config.anneal_steps = 0;
  const SynthResult plain = SynthesizeGrasps(*mug, cloud, config, 5);
  ASSERT_FALSE(plain.grasps.empty());
  EXPECT_NE(plain.grasps[0].pose, r.grasps[0].pose);
}

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// The committed-records path: a dataset rebuilt from its grasp records and seed is the saved
// dataset byte for byte, for any thread count.
TEST(GenerateDataset, RebuildsFromGraspRecordsByteForByte) {
  GenerateConfig config = Micro(3);
  config.size = "micro";
  config.synth.anneal_steps = 20;  // the manifest then carries the per-category reports too
  absl::StatusOr<dataset::Dataset> ds = GenerateDataset(config);
  ASSERT_TRUE(ds.ok()) << ds.status();
  const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                     ("negrasp_records_test_" + std::to_string(::getpid()));
  ASSERT_TRUE(ds->Save((root / "original").string()).ok());
  ASSERT_TRUE(SaveRecords(*ds, (root / "records").string()).ok());
  absl::StatusOr<dataset::Dataset> rebuilt = RebuildFromRecords((root / "records").string(), 2);
  ASSERT_TRUE(rebuilt.ok()) << rebuilt.status();
  ASSERT_TRUE(rebuilt->Save((root / "rebuilt").string()).ok());
  for (const char* file :
       {"manifest.json", "objects.bin", "grasps.bin", "positives.jsonl", "neggrasp.jsonl"}) {
    EXPECT_EQ(ReadBytes(root / "original" / file), ReadBytes(root / "rebuilt" / file)) << file;
  }

  // A record naming an object the config does not generate is refused, not dropped.
  std::vector<dataset::GraspRecord> grasps = ds->grasps;
  grasps[0].object_id = "mug_999";
  ASSERT_TRUE(dataset::SaveGraspRecords((root / "records" / "grasps.bin").string(), grasps).ok());
  EXPECT_THAT(RebuildFromRecords((root / "records").string()).status().message(),
              ::testing::HasSubstr("mug_999"));
  std::filesystem::remove_all(root);
}

TEST(GenerateDataset, SameDatasetForEveryThreadCount) {
  GenerateConfig config = Micro(3);
  absl::StatusOr<dataset::Dataset> one = GenerateDataset(config);
  config.threads = 2;
  absl::StatusOr<dataset::Dataset> two = GenerateDataset(config);
  ASSERT_TRUE(one.ok() && two.ok());
  ASSERT_EQ(one->grasps.size(), two->grasps.size());
  for (size_t i = 0; i < one->grasps.size(); ++i) {
    EXPECT_EQ(one->grasps[i].pose, two->grasps[i].pose);
    EXPECT_EQ(one->grasps[i].object_id, two->grasps[i].object_id);
  }
}

TEST(SizePreset, KnownSizes) {
  EXPECT_EQ(SizePreset("tiny")->categories.size(), 6u);
  EXPECT_EQ(SizePreset("small")->train_objects, 8);
  EXPECT_EQ(SizePreset("nope").status().code(), absl::StatusCode::kInvalidArgument);
  const std::vector<int> picked = PickInstances("mug", 8, 3);
  int test = 0;
  for (int i : picked) test += objects::IsTestInstance("mug", i);
  EXPECT_EQ(picked.size(), 11u);
  EXPECT_EQ(test, 3);
}

}  // namespace
}  // namespace negrasp::gen_dataset
