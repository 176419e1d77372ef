// The case assignment of a shard and every refusal of the shard-set check, on manifests built
// here; the merge of real shard outputs is eval_shard_merge_test.
#include "tools/eval/eval_shards.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace negrasp::eval {
namespace {

std::vector<EvalCase> Cases(int n) {
  std::vector<EvalCase> cases(n);
  for (int i = 0; i < n; ++i) cases[i].id = 10 * i;  // ids are not positions
  return cases;
}

TEST(ShardCasesTest, PositionModuloShardCountAndTogetherEveryCaseOnce) {
  const std::vector<EvalCase> cases = Cases(8);
  EXPECT_EQ(CaseIds(*ShardCases(cases, 0, 3)), (std::vector<int>{0, 30, 60}));
  EXPECT_EQ(CaseIds(*ShardCases(cases, 1, 3)), (std::vector<int>{10, 40, 70}));
  EXPECT_EQ(CaseIds(*ShardCases(cases, 2, 3)), (std::vector<int>{20, 50}));
  EXPECT_EQ(CaseIds(*ShardCases(cases, 0, 1)), CaseIds(cases));
  EXPECT_TRUE(ShardCases(cases, 0, 20)->size() == 1 && ShardCases(cases, 9, 20)->empty());
}

TEST(ShardCasesTest, IndexOutsideTheShardCountIsInvalid) {
  EXPECT_EQ(ShardCases(Cases(4), 3, 3).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(ShardCases(Cases(4), -1, 3).status().message().find("--shard"), std::string::npos);
  EXPECT_NE(ShardCases(Cases(4), 0, 0).status().message().find("--num_shards"), std::string::npos);
}

class ShardSetTest : public ::testing::Test {
 protected:
  // The three shards of one evaluation of 8 cases.
  void SetUp() override {
    const std::vector<EvalCase> cases = Cases(8);
    ids_ = CaseIds(cases);
    RunConfig config{"00ff", "test", 0, {"bon", "full@N=4"}, {1, 2}, true, false, 8};
    for (int i = 0; i < 3; ++i) {
      ShardManifest m;
      m.config = config;
      m.shard = i;
      m.num_shards = 3;
      m.case_ids = CaseIds(*ShardCases(cases, i, 3));
      m.models = {"small"};
      m.dir = "shard-" + std::to_string(i);
      shards_.push_back(m);
    }
  }

  // The check's message; "" when it passes.
  std::string Refusal() const {
    absl::Status s = CheckShardSet(shards_, "00ff", ids_);
    if (s.ok()) return "";
    EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition) << s;
    return std::string(s.message());
  }

  std::vector<int> ids_;
  std::vector<ShardManifest> shards_;
};

TEST_F(ShardSetTest, TheShardsOfOneEvaluationPass) { EXPECT_EQ(Refusal(), ""); }

TEST_F(ShardSetTest, AnotherConfigurationIsRefusedNamingTheField) {
  const std::vector<ShardManifest> all = shards_;
  shards_[1].config.methods = {"bon"};
  EXPECT_NE(Refusal().find("shard 1 (shard-1) is another evaluation than shard 0 (shard-0): "
                           "methods"),
            std::string::npos)
      << Refusal();
  shards_ = all;
  shards_[2].config.seeds = {1};
  EXPECT_NE(Refusal().find("seeds"), std::string::npos);
  shards_ = all;
  shards_[2].config.validate = false;
  EXPECT_NE(Refusal().find("validate"), std::string::npos);
}

TEST_F(ShardSetTest, AnotherDatasetOrModelIsRefused) {
  EXPECT_NE(CheckShardSet(shards_, "beef", ids_)
                .message()
                .find("ran on dataset 00ff, --dataset "
                      "is beef"),
            std::string::npos);
  shards_[2].models = {"small-retrained"};
  EXPECT_NE(Refusal().find("different sampler models: small, small-retrained"), std::string::npos);
}

TEST_F(ShardSetTest, MissingDuplicateOrOverlappingShardsAreRefused) {
  std::vector<ShardManifest> all = shards_;
  shards_.erase(shards_.begin() + 1);
  EXPECT_NE(Refusal().find("missing shards 1 of 3"), std::string::npos) << Refusal();
  shards_ = all;
  shards_.push_back(all[1]);
  shards_.back().dir = "copy";
  EXPECT_NE(Refusal().find("shard 1 given twice: shard-1 and copy"), std::string::npos);
  shards_ = all;
  shards_[2].num_shards = 4;
  EXPECT_NE(Refusal().find("is one of 4 shards"), std::string::npos);
  shards_ = all;
  shards_[2].case_ids.push_back(0);
  EXPECT_NE(Refusal().find("case 0 is in shards 0 and 2"), std::string::npos);
  shards_ = all;
  shards_[2].case_ids.pop_back();
  EXPECT_NE(Refusal().find("case 50 is in no shard"), std::string::npos);
  shards_ = all;
  shards_[2].case_ids.push_back(999);
  EXPECT_NE(Refusal().find("the shards hold 9 cases"), std::string::npos);
}

TEST(ShardManifestTest, RoundTripsAndIsFoundUnderItsParent) {
  const std::filesystem::path root =
      std::filesystem::path(::testing::TempDir()) / "eval_shards_test";
  std::filesystem::remove_all(root);
  ShardManifest m;
  m.config = {"0123", "train", 5, {"full@N=4;S=5"}, {3}, false, true, 5};
  m.num_shards = 2;
  m.case_ids = {4, 9};
  m.models = {"small"};
  for (int i : {1, 0}) {
    m.shard = i;
    std::filesystem::create_directories(root / ("shard-" + std::to_string(i)));
    ASSERT_TRUE(WriteShardManifest((root / ("shard-" + std::to_string(i))).string(), m).ok());
  }
  absl::StatusOr<std::vector<ShardManifest>> found = FindShards({root.string()});
  ASSERT_TRUE(found.ok()) << found.status();
  ASSERT_EQ(found->size(), 2u);
  EXPECT_EQ((*found)[0].shard, 0);
  EXPECT_EQ((*found)[0].dir, (root / "shard-0").string());
  EXPECT_EQ((*found)[1].config.methods, m.config.methods);
  EXPECT_EQ((*found)[1].config.seeds, m.config.seeds);
  EXPECT_EQ((*found)[1].config.limit, 5);
  EXPECT_TRUE((*found)[1].config.physics_checked_selection);
  EXPECT_EQ((*found)[1].case_ids, m.case_ids);
  EXPECT_EQ(FindShards({(root / "shard-0" / "predictions").string()}).status().code(),
            absl::StatusCode::kNotFound);
  std::ofstream(root / "shard-1" / kShardManifestFile) << "{\"shard\": 1}";
  EXPECT_EQ(ReadShardManifest((root / "shard-1").string()).status().code(),
            absl::StatusCode::kDataLoss);
}

TEST(DatasetFingerprintTest, FollowsTheContentsNotThePath) {
  const std::filesystem::path root =
      std::filesystem::path(::testing::TempDir()) / "eval_fingerprint_test";
  std::filesystem::remove_all(root);
  for (const char* d : {"a", "b"}) {
    std::filesystem::create_directories(root / d);
    std::ofstream(root / d / "manifest.json") << "{}";
    std::ofstream(root / d / "neggrasp.jsonl") << "{\"text\":\"x\"}\n";
  }
  const std::string a = *DatasetFingerprint((root / "a").string());
  EXPECT_EQ(a.size(), 16u);
  EXPECT_EQ(*DatasetFingerprint((root / "b").string()), a);
  std::ofstream(root / "b" / "neggrasp.jsonl", std::ios::app) << "{\"text\":\"y\"}\n";
  EXPECT_NE(*DatasetFingerprint((root / "b").string()), a);
  EXPECT_EQ(DatasetFingerprint((root / "missing").string()).status().code(),
            absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace negrasp::eval
