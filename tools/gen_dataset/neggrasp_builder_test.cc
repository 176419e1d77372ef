#include "tools/gen_dataset/neggrasp_builder.h"

#include <gtest/gtest.h>

#include <set>

#include "tools/gen_dataset/dataset_stats.h"

namespace negrasp::gen_dataset {
namespace {

dataset::ObjectRecord Object(const std::string& id, const std::string& category,
                             std::vector<std::string> parts, dataset::Split split) {
  dataset::ObjectRecord o;
  o.id = id;
  o.category = category;
  o.part_names = std::move(parts);
  o.split = split;
  for (int k = 0; k < 8; ++k) {
    o.points.push_back({0.01f * k, 0.f, 0.f});
    o.normals.push_back({0.f, 0.f, 1.f});
    o.labels.push_back(k % static_cast<int>(o.part_names.size()));
  }
  return o;
}

// A grasp whose links {3, 6, 16} touch `part` and whose clearances are `clearance` (m).
dataset::GraspRecord Grasp(const std::string& object_id, std::vector<float> clearance) {
  dataset::GraspRecord g;
  g.object_id = object_id;
  g.part_clearance_m = clearance;
  g.link_contact_part.fill(-1);
  int slot = 0;
  for (size_t p = 0; p < clearance.size(); ++p) {
    if (clearance[p] < dataset::kTouchThresholdM) {
      g.touched_parts.push_back(static_cast<int>(p));
      for (int l : {3, 6, 16}) {
        if (g.link_contact_part[l] < 0) {
          g.link_contact_part[l] = static_cast<int>(p);
          g.contacts[slot++] = {{0.f, 0.f, 0.f}, 1.f, l};
        }
      }
    }
  }
  return g;
}

// Mug A: grasp 0 touches the handle, grasps 1 and 2 hold the body 20 mm / 7 mm from it.
// Mug B: every grasp touches the body and keeps far from the handle: nothing contested.
// Knife (test split): grasp 5 on the blade, grasp 6 on the handle.
dataset::Dataset HandBuilt() {
  dataset::Dataset ds;
  ds.objects.push_back(Object("mug_a", "mug", {"mug_body", "mug_handle"}, dataset::Split::kTrain));
  ds.objects.push_back(Object("mug_b", "mug", {"mug_body", "mug_handle"}, dataset::Split::kTrain));
  ds.objects.push_back(
      Object("knife_a", "knife", {"knife_blade", "knife_handle"}, dataset::Split::kTest));
  ds.grasps.push_back(Grasp("mug_a", {0.015f, 0.001f}));
  ds.grasps.push_back(Grasp("mug_a", {0.000f, 0.020f}));
  ds.grasps.push_back(Grasp("mug_a", {0.002f, 0.007f}));  // borderline: neither group
  ds.grasps.push_back(Grasp("mug_b", {0.000f, 0.030f}));
  ds.grasps.push_back(Grasp("mug_b", {0.001f, 0.025f}));
  ds.grasps.push_back(Grasp("knife_a", {0.000f, 0.040f}));
  ds.grasps.push_back(Grasp("knife_a", {0.050f, 0.001f}));
  return ds;
}

TEST(MineContestedParts, HandBuiltExample) {
  const dataset::Dataset ds = HandBuilt();
  const std::vector<ContestedPart> parts = MineContestedParts(ds);
  ASSERT_EQ(parts.size(), 4u);
  // mug_a body: touched by 1, 2; avoided by 0 (15 mm).
  EXPECT_EQ(parts[0].object_index, 0);
  EXPECT_EQ(parts[0].part, 0);
  EXPECT_EQ(parts[0].touching, (std::vector<int>{1, 2}));
  EXPECT_EQ(parts[0].avoiding, (std::vector<int>{0}));
  // mug_a handle: touched by 0, avoided by 1 only (grasp 2 at 7 mm is in the gap).
  EXPECT_EQ(parts[1].part, 1);
  EXPECT_EQ(parts[1].touching, (std::vector<int>{0}));
  EXPECT_EQ(parts[1].avoiding, (std::vector<int>{1}));
  // knife blade and handle both contested; mug_b contributes nothing.
  EXPECT_EQ(parts[2].object_index, 2);
  EXPECT_EQ(parts[3].object_index, 2);
  for (const auto& p : parts) EXPECT_NE(p.object_index, 1);
}

TEST(BuildInstructions, EveryNegatedInstructionNamesItsForbiddenPart) {
  dataset::Dataset ds = HandBuilt();
  const BuildReport report = BuildInstructions(&ds, BuildOptions{});
  EXPECT_EQ(report.contested_parts, 4);
  EXPECT_EQ(report.cases, 4);  // one avoiding grasp per contested part.
  EXPECT_EQ(ds.positives.size(), ds.grasps.size());
  ASSERT_EQ(ds.neggrasp.size(), 4u);
  std::set<std::pair<int, std::string>> cases;
  for (const auto& in : ds.neggrasp) {
    const auto& o = ds.objects[ds.ObjectIndex(in.object_id)];
    EXPECT_TRUE(instructions::HasExplicitNegativeNaming(
        in.text, instructions::PartMentions(o.category, in.forbidden_part)))
        << in.text;
    // The reference grasp keeps more than 10 mm from its forbidden part.
    const int part = std::find(o.part_names.begin(), o.part_names.end(), in.forbidden_part) -
                     o.part_names.begin();
    EXPECT_GT(ds.grasps[in.grasp_index].part_clearance_m[part], dataset::kAvoidThresholdM);
    for (const auto& t : in.target_parts) EXPECT_NE(t, in.forbidden_part);
    cases.insert({in.grasp_index, in.forbidden_part});
  }
  EXPECT_EQ(cases.size(), 4u);
  EXPECT_TRUE(cases.count({1, "mug_handle"}));
  EXPECT_FALSE(cases.count({2, "mug_handle"}));
  EXPECT_TRUE(ds.Validate().ok()) << ds.Validate();

  // Deterministic.
  dataset::Dataset again = HandBuilt();
  BuildInstructions(&again, BuildOptions{});
  for (size_t i = 0; i < ds.neggrasp.size(); ++i) {
    EXPECT_EQ(ds.neggrasp[i].text, again.neggrasp[i].text);
  }
}

TEST(BuildInstructions, TheTestSplitMayHaveItsOwnWriter) {
  dataset::Dataset plain = HandBuilt();
  BuildInstructions(&plain, BuildOptions{});
  dataset::Dataset families = HandBuilt();
  BuildOptions options;
  options.test_writer = instructions::MakeWriter(instructions::WriterKind::kFamilies);
  BuildInstructions(&families, options);
  ASSERT_EQ(plain.neggrasp.size(), families.neggrasp.size());
  int test_cases = 0;
  for (size_t i = 0; i < plain.neggrasp.size(); ++i) {
    const auto& o = plain.objects[plain.ObjectIndex(plain.neggrasp[i].object_id)];
    const bool test = o.split == dataset::Split::kTest;
    test_cases += test;
    // The training split keeps the template writer; the test split's sentences are new.
    if (test) {
      EXPECT_NE(plain.neggrasp[i].text, families.neggrasp[i].text);
    } else {
      EXPECT_EQ(plain.neggrasp[i].text, families.neggrasp[i].text);
    }
    const dataset::InstructionRecord& in = families.neggrasp[i];
    EXPECT_TRUE(instructions::HasExplicitNegativeNaming(
        in.text, instructions::PartMentions(o.category, in.forbidden_part)))
        << in.text;
  }
  EXPECT_EQ(test_cases, 2);
}

TEST(Stats, CountsTheHandBuiltExample) {
  dataset::Dataset ds = HandBuilt();
  BuildInstructions(&ds, BuildOptions{});
  const DatasetStats s = ComputeStats(ds);
  EXPECT_EQ(s.negated, 4);
  EXPECT_EQ(s.negated_test, 2);
  EXPECT_EQ(s.scenes, 2);
  EXPECT_EQ(s.scene_part_pairs, 4);
  EXPECT_EQ(s.categories, 2);
  EXPECT_EQ(s.test_cells, 2);
  EXPECT_EQ(s.test_objects, 1);
  // Margins 15, 20, 40, 50 mm -> median 30 mm.
  EXPECT_NEAR(s.median_avoid_margin_mm, 30.0, 1e-3);
  EXPECT_GT(s.mean_characters, 20.0);
  EXPECT_NE(FormatStats(s).find("NegGrasp"), std::string::npos);
}

}  // namespace
}  // namespace negrasp::gen_dataset
