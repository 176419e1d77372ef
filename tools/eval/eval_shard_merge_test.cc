// The shard/merge identity (issue 20): the real negrasp-eval against a real local stack on
// data/tiny's test split, once as one run and once as three concurrent shards, then `score` on
// the one run and `merge` on the shards. Every per-case result must be the same in both (the
// stack is deterministic for a seeded request), and from the same records the merge must write
// the same prediction files, results.json and report.md, byte for byte. The records' wall-clock
// fields (latency_s, sample_s, refine_s) differ between any two runs, so they are zeroed in both
// sets of records before scoring; everything else is the tool's own output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/dataset/dataset.h"
#include "common/testing/service_process.h"
#include "common/testing/source_dir.h"
#include "nlohmann/json.hpp"
#include "tests/integration/cluster.h"
#include "tools/eval/eval_cases.h"
#include "tools/eval/eval_shards.h"

namespace negrasp::eval {
namespace {

namespace fs = std::filesystem;

// Small steering so that 8 cases x 2 methods x 2 runs stay within seconds.
const char kMethods[] = "bon@N=4;S=5,full@N=4;S=5";
const std::vector<std::string> kMethodFiles = {"bon_N_4_S_5", "full_N_4_S_5"};
constexpr int kShards = 3;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct EvalRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

EvalRun RunEval(const std::vector<std::string>& args, const fs::path& log) {
  std::string command = testing::BinaryPath("negrasp-eval");
  for (const std::string& a : args) absl::StrAppend(&command, " '", a, "'");
  absl::StrAppend(&command, " > '", log.string(), "' 2>&1");
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, Slurp(log)};
}

// The records of `method_file` with their wall-clock fields zeroed, written back in place.
std::vector<Prediction> ZeroTimings(const fs::path& dir, const std::string& method_file) {
  const std::string path = (dir / "predictions" / (method_file + ".jsonl")).string();
  absl::StatusOr<std::vector<Prediction>> rows = ReadPredictions(path);
  EXPECT_TRUE(rows.ok()) << rows.status();
  if (!rows.ok()) return {};
  for (Prediction& p : *rows) p.latency_s = p.sample_s = p.refine_s = 0;
  EXPECT_TRUE(WritePredictions(path, *rows).ok());
  return *rows;
}

void ExpectSameResult(const Prediction& a, const Prediction& b) {
  SCOPED_TRACE(absl::StrCat("case ", a.case_id));
  EXPECT_EQ(a.case_id, b.case_id);
  EXPECT_EQ(a.code, b.code) << a.error << " / " << b.error;
  EXPECT_EQ(a.pose, b.pose);
  EXPECT_EQ(a.no_region, b.no_region);
  EXPECT_EQ(a.parsed_forbidden, b.parsed_forbidden);
  EXPECT_EQ(a.forbidden_points, b.forbidden_points);
  EXPECT_EQ(a.stable, b.stable);
  EXPECT_EQ(a.physics_penetration_m, b.physics_penetration_m);
  EXPECT_EQ(a.unique_particles, b.unique_particles);
  EXPECT_EQ(a.firing_rate, b.firing_rate);
  EXPECT_EQ(a.model, b.model);
}

TEST(EvalShardMergeTest, MergedShardsScoreExactlyLikeOneRun) {
  const std::string dataset_dir = testing::SourceDir() + "/data/tiny";
  absl::StatusOr<dataset::Dataset> data = dataset::Dataset::Load(dataset_dir);
  ASSERT_TRUE(data.ok()) << data.status() << " (scripts/test.sh rebuilds data/tiny)";
  const std::vector<EvalCase> cases = TestCases(*data, 0);
  ASSERT_GE(cases.size(), static_cast<size_t>(kShards));

  testing::LocalCluster cluster;
  ASSERT_TRUE(cluster.Start().ok());
  const fs::path root = fs::path(::testing::TempDir()) / "eval_shard_merge_test";
  fs::remove_all(root);
  fs::create_directories(root);
  const std::vector<std::string> common = {"--dataset=" + dataset_dir,
                                           "--target=" + cluster.gateway().address(),
                                           std::string("--methods=") + kMethods, "--concurrency=2"};
  auto with = [&common](std::vector<std::string> args) {
    args.insert(args.begin() + 1, common.begin(), common.end());
    return args;
  };
  const fs::path single = root / "single", shards = root / "shards";
  EvalRun one = RunEval(with({"run", "--out=" + single.string()}), root / "single.log");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  // The shards run at once, as n processes (or pods) against one stack do.
  std::vector<std::future<EvalRun>> running;
  for (int i = 0; i < kShards; ++i) {
    const fs::path dir = shards / ("shard-" + std::to_string(i));
    running.push_back(
        std::async(std::launch::async, RunEval,
                   with({"run", "--shard=" + std::to_string(i),
                         "--num_shards=" + std::to_string(kShards), "--out=" + dir.string()}),
                   root / ("shard-" + std::to_string(i) + ".log")));
  }
  for (int i = 0; i < kShards; ++i) {
    const fs::path dir = shards / ("shard-" + std::to_string(i));
    EvalRun s = running[i].get();
    ASSERT_EQ(s.exit_code, 0) << s.output;
    // Shard i holds the cases at positions i, i + 3, ... of the case list.
    absl::StatusOr<ShardManifest> m = ReadShardManifest(dir.string());
    ASSERT_TRUE(m.ok()) << m.status();
    std::vector<int> expected;
    for (size_t k = i; k < cases.size(); k += kShards) expected.push_back(cases[k].id);
    EXPECT_EQ(m->case_ids, expected);
    EXPECT_EQ(m->config.cases_total, static_cast<int>(cases.size()));
  }

  // Per case, the sharded run answered as the single one did.
  for (const std::string& method_file : kMethodFiles) {
    SCOPED_TRACE(method_file);
    std::vector<Prediction> whole = ZeroTimings(single, method_file);
    std::map<int, Prediction> by_id;
    for (int i = 0; i < kShards; ++i) {
      for (Prediction& p : ZeroTimings(shards / ("shard-" + std::to_string(i)), method_file)) {
        by_id[p.case_id] = p;
      }
    }
    ASSERT_EQ(whole.size(), cases.size());
    ASSERT_EQ(by_id.size(), cases.size());
    int answered = 0;
    for (const Prediction& p : whole) {
      ExpectSameResult(p, by_id[p.case_id]);
      answered += p.code == 0;
    }
    EXPECT_GT(answered, 0) << "no case was answered: nothing would be compared";
  }

  // Scoring: one run's tables and the merged shards' tables, byte for byte.
  const std::vector<std::string> scoring = {"--bootstrap=200", "--min_cell_cases=0",
                                            "--baseline=bon@N=4;S=5"};
  std::vector<std::string> score_args = with({"score", "--out=" + single.string()});
  score_args.insert(score_args.end(), scoring.begin(), scoring.end());
  EvalRun scored = RunEval(score_args, root / "score.log");
  ASSERT_EQ(scored.exit_code, 0) << scored.output;
  const fs::path merged = root / "merged";
  std::vector<std::string> merge_args = {"merge", "--dataset=" + dataset_dir,
                                         "--inputs=" + shards.string(), "--out=" + merged.string()};
  merge_args.insert(merge_args.end(), scoring.begin(), scoring.end());
  EvalRun merge = RunEval(merge_args, root / "merge.log");
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  for (const std::string& method_file : kMethodFiles) {
    const fs::path rel = fs::path("predictions") / (method_file + ".jsonl");
    EXPECT_EQ(Slurp(merged / rel), Slurp(single / rel)) << rel;
  }
  const std::string results = Slurp(single / "results.json");
  EXPECT_NE(results.find("\"cases_total\": " + std::to_string(cases.size())), std::string::npos);
  EXPECT_EQ(Slurp(merged / "results.json"), results);
  EXPECT_FALSE(Slurp(single / "report.md").empty());
  EXPECT_EQ(Slurp(merged / "report.md"), Slurp(single / "report.md"));

  // Refusals: a shard left out, and a shard of another evaluation.
  EvalRun partial =
      RunEval({"merge", "--dataset=" + dataset_dir,
               "--inputs=" + (shards / "shard-0").string() + "," + (shards / "shard-2").string(),
               "--out=" + (root / "partial").string()},
              root / "partial.log");
  EXPECT_EQ(partial.exit_code, 1);
  EXPECT_NE(partial.output.find("missing shards 1 of 3"), std::string::npos) << partial.output;
  const fs::path other = root / "other";
  fs::copy(shards, other, fs::copy_options::recursive);
  nlohmann::json manifest = nlohmann::json::parse(Slurp(other / "shard-1" / kShardManifestFile));
  manifest["config"]["seeds"] = {2};
  std::ofstream(other / "shard-1" / kShardManifestFile) << manifest.dump();
  EvalRun mixed = RunEval({"merge", "--dataset=" + dataset_dir, "--inputs=" + other.string(),
                           "--out=" + (root / "mixed").string()},
                          root / "mixed.log");
  EXPECT_EQ(mixed.exit_code, 1);
  EXPECT_NE(mixed.output.find("is another evaluation than shard 0"), std::string::npos)
      << mixed.output;
  EXPECT_FALSE(fs::exists(root / "partial" / "results.json"));
}

}  // namespace
}  // namespace negrasp::eval
