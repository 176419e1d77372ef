#include "tools/gen_dataset/generate.h"

#include <gtest/gtest.h>

#include <filesystem>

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
    double pose[28];
    for (int k = 0; k < 28; ++k) pose[k] = g.pose[k];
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
