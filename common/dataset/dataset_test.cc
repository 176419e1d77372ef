#include "common/dataset/dataset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

namespace negrasp::dataset {
namespace {

namespace fs = std::filesystem;

class DatasetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("negrasp_dataset_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static Dataset MakeSmall() {
    Dataset ds;
    ds.manifest.seed = 42;
    ds.manifest.generator_json = R"({"size":"unit"})";
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(-0.1f, 0.1f);
    for (int i = 0; i < 2; ++i) {
      ObjectRecord o;
      o.id = "mug_000" + std::to_string(i);
      o.category = "mug";
      o.part_names = {"mug_body", "mug_handle"};
      o.split = i == 0 ? Split::kTrain : Split::kTest;
      for (int k = 0; k < 50; ++k) {
        o.points.push_back({u(rng), u(rng), u(rng)});
        o.normals.push_back({0.f, 0.f, 1.f});
        o.labels.push_back(k % 2);
      }
      ds.objects.push_back(o);
    }
    for (int i = 0; i < 3; ++i) {
      GraspRecord g;
      g.object_id = ds.objects[i % 2].id;
      for (int k = 0; k < kPoseDim; ++k) g.pose[k] = u(rng);
      g.contacts[0] = {{0.01f, 0.02f, 0.03f}, 1.f, 3};
      g.contacts[1] = {{0.04f, 0.05f, 0.06f}, 1.f, 14};
      g.part_clearance_m = {0.001f, 0.02f};
      g.touched_parts = {0};
      g.link_contact_part.fill(-1);
      g.link_contact_part[3] = 0;
      g.link_contact_part[14] = 0;
      g.penetration_m = 0.002f;
      g.stable = i == 2 ? 1 : -1;
      g.target_part = 0;
      ds.grasps.push_back(g);
    }
    InstructionRecord p;
    p.grasp_index = 0;
    p.object_id = ds.grasps[0].object_id;
    p.text = "Hold the mug by its body with the thumb and index finger.";
    p.target_parts = {"mug_body"};
    p.intent = "hold";
    ds.positives.push_back(p);
    InstructionRecord n;
    n.grasp_index = 1;
    n.object_id = ds.grasps[1].object_id;
    n.kind = InstructionKind::kNegated;
    n.text = "Grasp the mug by the body, but never touch the handle.";
    n.forbidden_part = "mug_handle";
    n.target_parts = {"mug_body"};
    n.tone = "casual";
    n.clause_order = "negation_last";
    n.expression = "never_touch";
    n.has_reason = false;
    ds.neggrasp.push_back(n);
    return ds;
  }

  void Overwrite(const std::string& name, const std::string& bytes) {
    std::ofstream out(dir_ / name, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  std::string Read(const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }

  fs::path dir_;
};

TEST_F(DatasetTest, RoundTrip) {
  Dataset ds = MakeSmall();
  ASSERT_TRUE(ds.Save(dir_.string()).ok());
  absl::StatusOr<Dataset> loaded = Dataset::Load(dir_.string());
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->manifest.seed, 42u);
  EXPECT_EQ(loaded->manifest.counts.at("grasps"), 3);
  EXPECT_EQ(loaded->manifest.counts.at("objects_test"), 1);
  ASSERT_EQ(loaded->objects.size(), 2u);
  EXPECT_EQ(loaded->objects[1].split, Split::kTest);
  EXPECT_EQ(loaded->objects[0].points, ds.objects[0].points);
  EXPECT_EQ(loaded->objects[0].labels, ds.objects[0].labels);
  EXPECT_EQ(loaded->objects[0].part_names, ds.objects[0].part_names);
  ASSERT_EQ(loaded->grasps.size(), 3u);
  EXPECT_EQ(loaded->grasps[2].pose, ds.grasps[2].pose);
  EXPECT_EQ(loaded->grasps[2].stable, 1);
  EXPECT_EQ(loaded->grasps[0].contacts[1].link, 14);
  EXPECT_FLOAT_EQ(loaded->grasps[0].contacts[1].xyz[2], 0.06f);
  EXPECT_EQ(loaded->grasps[0].contacts[2].link, kNoLink);
  EXPECT_EQ(loaded->grasps[0].part_clearance_m, ds.grasps[0].part_clearance_m);
  EXPECT_EQ(loaded->grasps[0].link_contact_part, ds.grasps[0].link_contact_part);
  ASSERT_EQ(loaded->neggrasp.size(), 1u);
  EXPECT_EQ(loaded->neggrasp[0].text, ds.neggrasp[0].text);
  EXPECT_EQ(loaded->neggrasp[0].forbidden_part, "mug_handle");
  EXPECT_EQ(loaded->neggrasp[0].kind, InstructionKind::kNegated);
  EXPECT_EQ(loaded->positives[0].intent, "hold");
  EXPECT_EQ(loaded->manifest.generator_json, R"({"size":"unit"})");
}

TEST_F(DatasetTest, TruncatedBinaryIsDataLoss) {
  Dataset ds = MakeSmall();
  ASSERT_TRUE(ds.Save(dir_.string()).ok());
  std::string bytes = Read("grasps.bin");
  Overwrite("grasps.bin", bytes.substr(0, bytes.size() - 10));
  absl::StatusOr<Dataset> loaded = Dataset::Load(dir_.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_NE(loaded.status().message().find("grasps.bin"), std::string::npos);
  EXPECT_NE(loaded.status().message().find("truncated"), std::string::npos);
}

TEST_F(DatasetTest, FlippedByteFailsChecksum) {
  Dataset ds = MakeSmall();
  ASSERT_TRUE(ds.Save(dir_.string()).ok());
  std::string bytes = Read("objects.bin");
  bytes[100] ^= 0x5A;
  Overwrite("objects.bin", bytes);
  absl::StatusOr<Dataset> loaded = Dataset::Load(dir_.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_NE(loaded.status().message().find("checksum"), std::string::npos);
}

TEST_F(DatasetTest, BadMagicAndVersion) {
  Dataset ds = MakeSmall();
  ASSERT_TRUE(ds.Save(dir_.string()).ok());
  std::string bytes = Read("objects.bin");
  std::string bad_magic = bytes;
  bad_magic[0] = 'X';
  Overwrite("objects.bin", bad_magic);
  absl::StatusOr<Dataset> loaded = Dataset::Load(dir_.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find("bad magic"), std::string::npos);

  std::string bad_version = bytes;
  bad_version[8] = 99;
  Overwrite("objects.bin", bad_version);
  loaded = Dataset::Load(dir_.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), absl::StatusCode::kFailedPrecondition);
}

TEST_F(DatasetTest, TruncatedJsonLinesAndMissingFile) {
  Dataset ds = MakeSmall();
  ASSERT_TRUE(ds.Save(dir_.string()).ok());
  std::string text = Read("neggrasp.jsonl");
  Overwrite("neggrasp.jsonl", text.substr(0, text.size() / 2));
  absl::StatusOr<Dataset> loaded = Dataset::Load(dir_.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_NE(loaded.status().message().find("neggrasp.jsonl:1"), std::string::npos)
      << loaded.status();

  fs::remove(dir_ / "positives.jsonl");
  loaded = Dataset::Load(dir_.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), absl::StatusCode::kNotFound);
}

TEST_F(DatasetTest, ManifestCountMismatch) {
  Dataset ds = MakeSmall();
  ASSERT_TRUE(ds.Save(dir_.string()).ok());
  ds.neggrasp.push_back(ds.neggrasp[0]);
  // Rewrite only the instructions file: manifest counts now disagree.
  Dataset other = ds;
  fs::path dir2 = dir_.string() + "_b";
  ASSERT_TRUE(other.Save(dir2.string()).ok());
  fs::copy_file(dir2 / "neggrasp.jsonl", dir_ / "neggrasp.jsonl",
                fs::copy_options::overwrite_existing);
  fs::remove_all(dir2);
  absl::StatusOr<Dataset> loaded = Dataset::Load(dir_.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find("counts.neggrasp"), std::string::npos);
}

TEST_F(DatasetTest, ValidateRejectsInconsistentRecords) {
  Dataset ds = MakeSmall();
  ds.objects[0].labels[3] = 7;
  absl::Status s = ds.Save(dir_.string());
  EXPECT_EQ(s.code(), absl::StatusCode::kDataLoss);
  EXPECT_NE(s.message().find("label 7"), std::string::npos);

  ds = MakeSmall();
  ds.grasps[0].contacts[3].occupied = 1.f;  // occupied with link kNoLink.
  EXPECT_FALSE(ds.Validate().ok());

  ds = MakeSmall();
  ds.neggrasp[0].grasp_index = 9;
  EXPECT_NE(ds.Validate().message().find("out of range"), std::string::npos);

  ds = MakeSmall();
  ds.grasps[1].object_id = "nope";
  EXPECT_NE(ds.Validate().message().find("unknown object_id"), std::string::npos);
}

TEST(LinkNames, OrderMatchesReference) {
  EXPECT_STREQ(LinkNames()[0], "palm");
  EXPECT_STREQ(LinkNames()[3], "ffdistal");
  EXPECT_STREQ(LinkNames()[10], "lfmetacarpal");
  EXPECT_STREQ(LinkNames()[16], "thdistal");
}

}  // namespace
}  // namespace negrasp::dataset
