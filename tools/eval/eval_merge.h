#pragma once
// negrasp-eval merge (eval_shards.h): the shards' records, checked to be one evaluation's,
// reassembled in case order into the prediction files one run over every case would have
// written, so that scoring them gives that run's results.json and report.md.

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/dataset/dataset.h"
#include "tools/eval/eval_cases.h"
#include "tools/eval/eval_shards.h"

namespace negrasp::eval {

struct MergedRun {
  RunConfig config;             // the shards' one config: score with its methods, seeds, ...
  std::vector<EvalCase> cases;  // every case of that config's split and limit, in case order
  int num_shards = 0;
};

// Finds the shards under `inputs` (FindShards), checks them against `data` (loaded from
// `dataset_dir`) with CheckShardSet, and writes into `out_dir` the merged predictions/, a
// run_timing.json holding each shard's, and a shard.json of one shard of one (so the merged
// folder merges again). INVALID_ARGUMENT when `inputs` is empty; FAILED_PRECONDITION when a
// shard's predictions do not hold exactly the cases of its shard.json; the errors of
// FindShards and CheckShardSet as they are.
absl::StatusOr<MergedRun> MergeShards(const dataset::Dataset& data, const std::string& dataset_dir,
                                      const std::vector<std::string>& inputs,
                                      const std::string& out_dir);

}  // namespace negrasp::eval
