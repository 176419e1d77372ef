#pragma once
// Sharded evaluation (issue 20): n processes (or the pods of a Kubernetes Indexed Job) each run
// one shard of the cases against the gateway, and a merge step reassembles their per-case
// records into the prediction files one run over all cases would have written, so `score`
// builds the same results.json, report.md and figures from them.
//
//   std::vector<EvalCase> mine = ShardCases(cases, /*shard=*/1, /*num_shards=*/4);
//   ... run them, WritePredictions(...) ...
//   WriteShardManifest(out_dir, {config, 1, 4, ids_of(mine), models});
//   // later, once every shard is done:
//   ASSIGN_OR_RETURN(std::vector<ShardManifest> shards, FindShards({"out/shards"}));
//   RETURN_IF_ERROR(CheckShardSet(shards, DatasetFingerprint(dataset_dir), ids_of(cases)));
//
// Which case goes where: the case at position k of the case list (the split's cases in dataset
// order, after --limit's even spread) belongs to shard k mod n. Dataset order groups the cases
// of one object, so the modulo spreads every (category, forbidden part) cell, and every object,
// over the shards: the shards take about equally long, and the split is the same on every
// machine. Not a scheduler: a shard that fails is rerun as a whole.

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "tools/eval/eval_cases.h"

namespace negrasp::eval {

// The file a shard writes beside its predictions/ folder.
inline constexpr char kShardManifestFile[] = "shard.json";

// Everything that has to agree between the shards of one evaluation. Two shards run with any
// of these different are different evaluations and do not merge.
struct RunConfig {
  std::string dataset_fingerprint;  // DatasetFingerprint() of the dataset
  std::string split;                // "test" or "train"
  int limit = 0;                    // --limit
  std::vector<std::string> methods;
  std::vector<int> seeds;
  bool validate = false;
  bool physics_checked_selection = false;
  int cases_total = 0;  // cases of the split after --limit, over all shards
};

struct ShardManifest {
  RunConfig config;
  int shard = 0;
  int num_shards = 1;
  std::vector<int> case_ids;        // the shard's cases, in case order
  std::vector<std::string> models;  // the sampler models that answered, sorted, unique
  std::string dir;                  // where it was read from (not written)
};

// REQUIRES nothing: INVALID_ARGUMENT naming --shard or --num_shards unless
// 0 <= shard < num_shards.
absl::StatusOr<std::vector<EvalCase>> ShardCases(const std::vector<EvalCase>& cases, int shard,
                                                 int num_shards);

// FNV-1a 64 over the dataset's manifest.json and NegGrasp instructions, as 16 hex digits: the
// same dataset at any path gives the same fingerprint. NOT_FOUND when a file is unreadable.
absl::StatusOr<std::string> DatasetFingerprint(const std::string& dataset_dir);

absl::Status WriteShardManifest(const std::string& dir, const ShardManifest& manifest);
// DATA_LOSS when DIR/shard.json is not a manifest, NOT_FOUND when it is missing.
absl::StatusOr<ShardManifest> ReadShardManifest(const std::string& dir);

// The shards under `inputs`: an input holding shard.json is one shard, any other input stands
// for its immediate subfolders that hold one (so "out/shards" finds out/shards/shard-*).
// Sorted by shard index. NOT_FOUND when an input finds none.
absl::StatusOr<std::vector<ShardManifest>> FindShards(const std::vector<std::string>& inputs);

// FAILED_PRECONDITION, saying which shard and what differs, unless `shards` are exactly the
// shards 0..n-1 of one evaluation: one RunConfig among them, on the dataset of
// `dataset_fingerprint`, one sampler model, each index once, no case in two shards, and together
// exactly `case_ids` (the case list of that config's split and limit on the dataset).
absl::Status CheckShardSet(const std::vector<ShardManifest>& shards,
                           const std::string& dataset_fingerprint,
                           const std::vector<int>& case_ids);

}  // namespace negrasp::eval
