#include "tools/eval/eval_merge.h"

#include <filesystem>
#include <fstream>
#include <map>

#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"
#include "tools/eval/eval_methods.h"

namespace negrasp::eval {
namespace {

namespace fs = std::filesystem;

// One method and seed: every shard's predictions, in the order of `cases`.
absl::Status MergePredictions(const std::vector<ShardManifest>& shards,
                              const std::vector<EvalCase>& cases, const std::string& method,
                              int seed, const std::string& out_dir) {
  std::map<int, Prediction> by_id;
  for (const ShardManifest& shard : shards) {
    absl::StatusOr<std::vector<Prediction>> rows =
        ReadPredictions(PredictionFile(shard.dir, method, seed));
    if (!rows.ok()) {
      return absl::Status(rows.status().code(),
                          absl::StrCat("shard ", shard.shard, ": ", rows.status().message()));
    }
    std::vector<int> ids;
    for (const Prediction& p : *rows) ids.push_back(p.case_id);
    if (ids != shard.case_ids) {
      return absl::FailedPreconditionError(
          absl::StrCat("shard ", shard.shard, " (", shard.dir, "): the predictions of ", method,
                       " seed ", seed, " hold ", ids.size(), " cases, not the ",
                       shard.case_ids.size(), " of its ", kShardManifestFile));
    }
    for (Prediction& p : *rows) by_id[p.case_id] = std::move(p);
  }
  std::vector<Prediction> merged;
  for (const EvalCase& c : cases) merged.push_back(by_id.at(c.id));
  return WritePredictions(PredictionFile(out_dir, method, seed), merged);
}

}  // namespace

absl::StatusOr<MergedRun> MergeShards(const dataset::Dataset& data, const std::string& dataset_dir,
                                      const std::vector<std::string>& inputs,
                                      const std::string& out_dir) {
  if (inputs.empty()) return absl::InvalidArgumentError("--inputs is empty");
  absl::StatusOr<std::vector<ShardManifest>> shards = FindShards(inputs);
  if (!shards.ok()) return shards.status();
  MergedRun run;
  run.config = shards->front().config;
  run.num_shards = static_cast<int>(shards->size());
  absl::StatusOr<dataset::Split> split = dataset::ParseSplit(run.config.split);
  if (!split.ok()) return split.status();
  absl::StatusOr<std::string> fingerprint = DatasetFingerprint(dataset_dir);
  if (!fingerprint.ok()) return fingerprint.status();
  run.cases = TestCases(data, run.config.limit, *split);
  if (absl::Status s = CheckShardSet(*shards, *fingerprint, CaseIds(run.cases)); !s.ok()) return s;

  const fs::path out = out_dir;
  fs::create_directories(out / "predictions");
  for (const std::string& method : run.config.methods) {
    for (int seed : run.config.seeds) {
      if (absl::Status s = MergePredictions(*shards, run.cases, method, seed, out_dir); !s.ok()) {
        return s;
      }
    }
  }
  nlohmann::json timing;
  ShardManifest whole;  // the merged folder is one shard of one, so it merges again
  whole.config = run.config;
  whole.case_ids = CaseIds(run.cases);
  for (const ShardManifest& shard : *shards) {
    std::ifstream shard_timing(fs::path(shard.dir) / "run_timing.json");
    timing[absl::StrCat("shard ", shard.shard)] =
        nlohmann::json::parse(shard_timing, nullptr, /*allow_exceptions=*/false);
    if (whole.models.empty()) whole.models = shard.models;
  }
  std::ofstream(out / "run_timing.json") << timing.dump(2) << "\n";
  if (absl::Status w = WriteShardManifest(out.string(), whole); !w.ok()) return w;
  return run;
}

}  // namespace negrasp::eval
