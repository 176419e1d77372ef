#include "tools/gen_dataset/real_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/geometry/mesh_io.h"

namespace negrasp::gen_dataset {
namespace {

namespace fs = std::filesystem;

TEST(OakInkNames, CategoryTableAndPartNames) {
  EXPECT_EQ(OntologyCategoryForOakInk("fryingpan"), "frying_pan");
  EXPECT_EQ(OntologyCategoryForOakInk("frying_pan"), "frying_pan");
  EXPECT_EQ(OntologyCategoryForOakInk("scissor"), "scissors");
  EXPECT_EQ(OntologyCategoryForOakInk("wineglass"), "wine_glass");
  EXPECT_EQ(OntologyCategoryForOakInk("trigger_sprayer"), "spray_bottle");
  EXPECT_EQ(OntologyCategoryForOakInk("apple"), "");
  EXPECT_EQ(OntologyPartName("mug", "Handle"), "mug_handle");
  EXPECT_EQ(OntologyPartName("mug", "grip"), "mug_handle");
  EXPECT_EQ(OntologyPartName("mug", "rim"), "mug_rim");
  EXPECT_EQ(OntologyPartName("power_drill", "trigger"), "drill_trigger");
  EXPECT_EQ(OntologyPartName("mug", "mug_base"), "mug_base");
}

class OakInkDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("negrasp_oakink_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name()) /
           "mug_s001";
    fs::create_directories(dir_);
    // Body: a vertical cylinder r = 4 cm, h = 10 cm, offset by (1, 2, 3) m (shifted on load).
    geometry::PointCloud body, handle;
    for (int i = 0; i < 400; ++i) {
      const float a = 2.f * static_cast<float>(M_PI) * (i % 40) / 40.f;
      const float z = 0.1f * (i / 40) / 9.f;
      body.points.emplace_back(1.f + 0.04f * std::cos(a), 2.f + 0.04f * std::sin(a), 3.f + z);
    }
    for (int i = 0; i < 60; ++i) {
      const float a = static_cast<float>(M_PI) * i / 59.f - static_cast<float>(M_PI) / 2;
      handle.points.emplace_back(1.f + 0.05f + 0.03f * std::cos(a), 2.f,
                                 3.f + 0.05f + 0.03f * std::sin(a));
    }
    ASSERT_TRUE(geometry::WritePointCloudPly((dir_ / "part_00.ply").string(), body).ok());
    ASSERT_TRUE(geometry::WritePointCloudPly((dir_ / "part_01.ply").string(), handle).ok());
    Write("part_00.json", R"({"name": "body", "attr": ["contact"]})");
    Write("part_01.json", R"({"name": "Handle", "attr": []})");
  }
  void TearDown() override { fs::remove_all(dir_.parent_path()); }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  fs::path dir_;
};

TEST_F(OakInkDirTest, LoadsPartsCentredWithNormals) {
  OakInkObjectOptions options;
  options.num_points = 256;
  options.split = dataset::Split::kTest;
  absl::StatusOr<dataset::ObjectRecord> rec = LoadOakInkPartObject(dir_.string(), "mug", options);
  ASSERT_TRUE(rec.ok()) << rec.status();
  EXPECT_EQ(rec->id, "mug_s001");
  EXPECT_EQ(rec->category, "mug");
  EXPECT_EQ(rec->part_names, (std::vector<std::string>{"mug_body", "mug_handle"}));
  EXPECT_EQ(rec->split, dataset::Split::kTest);
  ASSERT_EQ(rec->points.size(), 256u);
  const std::vector<int> counts = dataset::PartPointCounts(*rec);
  EXPECT_GT(counts[0], 150);
  EXPECT_GT(counts[1], 10);
  float lo = 1e9f, hi = -1e9f;
  int outward = 0, body = 0;
  for (size_t i = 0; i < rec->points.size(); ++i) {
    lo = std::min(lo, rec->points[i][0]);
    hi = std::max(hi, rec->points[i][0]);
    const auto& n = rec->normals[i];
    EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.f, 1e-4f);
    if (rec->labels[i] == 0) {
      ++body;
      // Box x in [0.96, 1.08] -> centre 1.02: the body axis sits at x = -0.02 after centring.
      const float rx = rec->points[i][0] + 0.02f, ry = rec->points[i][1];
      outward += rx * n[0] + ry * n[1] > 0.f;
    }
  }
  EXPECT_NEAR(0.5f * (lo + hi), 0.f, 1e-3f);  // bounding-box centre at the origin (in x)
  EXPECT_GT(outward, body * 8 / 10);

  dataset::Dataset ds;
  ds.objects.push_back(*rec);
  EXPECT_TRUE(ds.Validate().ok()) << ds.Validate();
}

TEST_F(OakInkDirTest, ConvertRealDataWholeTree) {
  // dir_ is <tmp>/mug_s001; lay out OakBase/<category>/<obj>/ around a copy of it.
  const fs::path root = dir_.parent_path() / "OakBase";
  fs::create_directories(root / "mug");
  fs::create_directories(root / "apple" / "apple_1");
  fs::copy(dir_, root / "mug" / "mug_s001", fs::copy_options::recursive);
  std::string pose = "0.8, 0, 0, 0, 0, 0";
  for (int k = 0; k < 22; ++k) pose += ", 0.1";
  const fs::path json = dir_.parent_path() / "grasps.json";
  std::ofstream(json) << R"([{"cate_id": 1, "obj_id": "mug_s001", "action_id": 1, "dex_grasp": [)"
                      << pose << R"(], "guidance": "Use the mug."}])";
  RealDataReport report;
  absl::StatusOr<dataset::Dataset> ds =
      ConvertRealData(root.string(), {json.string()}, {"mug_s001"}, 3, &report);
  ASSERT_TRUE(ds.ok()) << ds.status();
  EXPECT_EQ(report.objects, 1);
  EXPECT_EQ(report.skipped_categories, 1);
  EXPECT_EQ(report.dexgys.grasps, 1);
  ASSERT_EQ(ds->objects.size(), 1u);
  EXPECT_EQ(ds->objects[0].split, dataset::Split::kTest);
  ASSERT_EQ(ds->positives.size(), 1u);
  EXPECT_EQ(ds->positives[0].text, "Use the mug.");
  EXPECT_EQ(ds->positives[0].intent, "use");
  EXPECT_TRUE(ds->neggrasp.empty());  // one grasp: nothing is contested.
  EXPECT_EQ(ConvertRealData((root / "nope").string(), {}, {}, 0).status().code(),
            absl::StatusCode::kNotFound);
}

TEST_F(OakInkDirTest, ErrorsNameTheFile) {
  fs::remove(dir_ / "part_01.json");
  absl::StatusOr<dataset::ObjectRecord> rec = LoadOakInkPartObject(dir_.string(), "mug", {});
  EXPECT_EQ(rec.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(rec.status().message().find("part_01.json"), std::string::npos);
  Write("part_01.json", "{not json");
  rec = LoadOakInkPartObject(dir_.string(), "mug", {});
  EXPECT_EQ(rec.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(LoadOakInkPartObject(dir_.string(), "apple", {}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(DexGys, ParseAndConvert) {
  std::string pose = "0.8, 0, 0, 0, 0, 0";
  for (int k = 0; k < 22; ++k) pose += ", 0.1";
  const std::string text =
      R"([{"cate_id": 3, "obj_id": "mug_s001", "action_id": 2, "dex_grasp": [)" + pose +
      R"(], "guidance": "Hold the mug by its handle."},
          {"cate_id": 3, "obj_id": "other", "action_id": 4, "dex_grasp": [)" +
      pose + R"(], "guidance": "Hand it over."}])";
  absl::StatusOr<std::vector<DexGysRecord>> records = ParseDexGysJson(text, "t.json");
  ASSERT_TRUE(records.ok()) << records.status();
  ASSERT_EQ(records->size(), 2u);
  EXPECT_EQ((*records)[0].action_id, 2);
  EXPECT_FLOAT_EQ((*records)[0].dex_grasp[0], 0.8f);
  EXPECT_EQ(IntentForActionId(2), "hold");
  EXPECT_EQ(IntentForActionId(4), "hand over");

  dataset::Dataset ds;
  dataset::ObjectRecord o;
  o.id = "mug_s001";
  o.category = "mug";
  o.part_names = {"mug_body", "mug_handle"};
  for (int i = 0; i < 100; ++i) {
    o.points.push_back({0.001f * i, 0.f, 0.f});
    o.normals.push_back({0.f, 0.f, 1.f});
    o.labels.push_back(i % 2);
  }
  ds.objects.push_back(o);
  DexGysConversion report;
  ASSERT_TRUE(AddDexGysRecords(*records, &ds, &report).ok());
  EXPECT_EQ(report.grasps, 1);
  EXPECT_EQ(report.skipped_unknown_object, 1);
  ASSERT_EQ(ds.grasps.size(), 1u);
  EXPECT_TRUE(ds.grasps[0].touched_parts.empty());  // the hand is 0.8 m away.
  EXPECT_GT(ds.grasps[0].part_clearance_m[0], 0.5f);
  ASSERT_EQ(ds.positives.size(), 1u);
  EXPECT_EQ(ds.positives[0].text, "Hold the mug by its handle.");
  EXPECT_EQ(ds.positives[0].intent, "hold");
  EXPECT_TRUE(ds.Validate().ok()) << ds.Validate();
}

TEST(DexGys, BadRecordsNamed) {
  EXPECT_EQ(ParseDexGysJson("{}", "t.json").status().code(), absl::StatusCode::kInvalidArgument);
  const absl::Status s =
      ParseDexGysJson(R"([{"obj_id": "a", "action_id": 1, "dex_grasp": [1, 2]}])", "t.json")
          .status();
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("record 0"), std::string::npos);
  EXPECT_NE(s.message().find("28"), std::string::npos);
  std::string pose = "0";
  for (int k = 1; k < 28; ++k) pose += ", 0";
  const absl::Status a =
      ParseDexGysJson(R"([{"obj_id": "a", "action_id": 9, "dex_grasp": [)" + pose + "]}]", "t.json")
          .status();
  EXPECT_NE(a.message().find("action_id 9"), std::string::npos);
}

}  // namespace
}  // namespace negrasp::gen_dataset
