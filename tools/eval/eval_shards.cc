#include "tools/eval/eval_shards.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/random/random.h"
#include "nlohmann/json.hpp"

namespace negrasp::eval {
namespace {

namespace fs = std::filesystem;

nlohmann::json ConfigJson(const RunConfig& c) {
  return {{"dataset_fingerprint", c.dataset_fingerprint},
          {"split", c.split},
          {"limit", c.limit},
          {"methods", c.methods},
          {"seeds", c.seeds},
          {"validate", c.validate},
          {"physics_checked_selection", c.physics_checked_selection},
          {"cases_total", c.cases_total}};
}

// The first field in which two configs differ, as "field: a vs b"; "" when equal.
std::string ConfigDifference(const RunConfig& a, const RunConfig& b) {
  const nlohmann::json ja = ConfigJson(a), jb = ConfigJson(b);
  for (const auto& [key, value] : ja.items()) {
    if (jb.at(key) != value)
      return absl::StrCat(key, ": ", value.dump(), " vs ", jb.at(key).dump());
  }
  return "";
}

absl::StatusOr<std::string> ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

absl::StatusOr<std::vector<EvalCase>> ShardCases(const std::vector<EvalCase>& cases, int shard,
                                                 int num_shards) {
  if (num_shards < 1) {
    return absl::InvalidArgumentError(absl::StrCat("--num_shards: ", num_shards, " < 1"));
  }
  if (shard < 0 || shard >= num_shards) {
    return absl::InvalidArgumentError(
        absl::StrCat("--shard: ", shard, " is outside 0..", num_shards - 1));
  }
  std::vector<EvalCase> mine;
  for (size_t k = shard; k < cases.size(); k += num_shards) mine.push_back(cases[k]);
  return mine;
}

absl::StatusOr<std::string> DatasetFingerprint(const std::string& dataset_dir) {
  std::string bytes;
  for (const char* name : {"manifest.json", "neggrasp.jsonl"}) {
    absl::StatusOr<std::string> text = ReadFile(fs::path(dataset_dir) / name);
    if (!text.ok()) return text.status();
    // The length keeps "ab"+"c" and "a"+"bc" apart.
    absl::StrAppend(&bytes, text->size(), ":", *text);
  }
  return absl::StrFormat("%016x", random::HashName(bytes));
}

absl::Status WriteShardManifest(const std::string& dir, const ShardManifest& m) {
  const fs::path path = fs::path(dir) / kShardManifestFile;
  std::ofstream out(path);
  if (!out) return absl::UnavailableError(absl::StrCat("cannot write ", path.string()));
  const nlohmann::json j = {{"config", ConfigJson(m.config)},
                            {"shard", m.shard},
                            {"num_shards", m.num_shards},
                            {"case_ids", m.case_ids},
                            {"models", m.models}};
  out << j.dump(2) << "\n";
  return out ? absl::OkStatus()
             : absl::UnavailableError(absl::StrCat("cannot write ", path.string()));
}

absl::StatusOr<ShardManifest> ReadShardManifest(const std::string& dir) {
  const fs::path path = fs::path(dir) / kShardManifestFile;
  absl::StatusOr<std::string> text = ReadFile(path);
  if (!text.ok()) return text.status();
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  ShardManifest m;
  m.dir = dir;
  try {
    const nlohmann::json& c = j.at("config");
    m.config.dataset_fingerprint = c.at("dataset_fingerprint").get<std::string>();
    m.config.split = c.at("split").get<std::string>();
    m.config.limit = c.at("limit").get<int>();
    m.config.methods = c.at("methods").get<std::vector<std::string>>();
    m.config.seeds = c.at("seeds").get<std::vector<int>>();
    m.config.validate = c.at("validate").get<bool>();
    m.config.physics_checked_selection = c.at("physics_checked_selection").get<bool>();
    m.config.cases_total = c.at("cases_total").get<int>();
    m.shard = j.at("shard").get<int>();
    m.num_shards = j.at("num_shards").get<int>();
    m.case_ids = j.at("case_ids").get<std::vector<int>>();
    m.models = j.at("models").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    return absl::DataLossError(absl::StrCat(path.string(), ": not a shard manifest: ", e.what()));
  }
  return m;
}

absl::StatusOr<std::vector<ShardManifest>> FindShards(const std::vector<std::string>& inputs) {
  std::vector<ShardManifest> shards;
  for (const std::string& input : inputs) {
    std::vector<std::string> dirs;
    if (fs::exists(fs::path(input) / kShardManifestFile)) {
      dirs.push_back(input);
    } else if (fs::is_directory(input)) {
      for (const auto& entry : fs::directory_iterator(input)) {
        if (fs::exists(entry.path() / kShardManifestFile)) dirs.push_back(entry.path().string());
      }
      std::sort(dirs.begin(), dirs.end());
    }
    if (dirs.empty()) {
      return absl::NotFoundError(
          absl::StrCat("--inputs: no ", kShardManifestFile, " in ", input, " or its subfolders"));
    }
    for (const std::string& dir : dirs) {
      absl::StatusOr<ShardManifest> m = ReadShardManifest(dir);
      if (!m.ok()) return m.status();
      shards.push_back(std::move(*m));
    }
  }
  std::stable_sort(
      shards.begin(), shards.end(),
      [](const ShardManifest& a, const ShardManifest& b) { return a.shard < b.shard; });
  return shards;
}

absl::Status CheckShardSet(const std::vector<ShardManifest>& shards,
                           const std::string& dataset_fingerprint,
                           const std::vector<int>& case_ids) {
  if (shards.empty()) return absl::FailedPreconditionError("no shards to merge");
  const ShardManifest& first = shards.front();
  if (first.config.dataset_fingerprint != dataset_fingerprint) {
    return absl::FailedPreconditionError(
        absl::StrCat("shard ", first.shard, " (", first.dir, ") ran on dataset ",
                     first.config.dataset_fingerprint, ", --dataset is ", dataset_fingerprint));
  }
  std::map<int, const ShardManifest*> by_index;
  std::map<int, int> shard_of_case;
  std::set<std::string> models;
  for (const ShardManifest& s : shards) {
    const std::string where = absl::StrCat("shard ", s.shard, " (", s.dir, ")");
    const std::string difference = ConfigDifference(first.config, s.config);
    if (!difference.empty()) {
      return absl::FailedPreconditionError(absl::StrCat(where, " is another evaluation than shard ",
                                                        first.shard, " (", first.dir,
                                                        "): ", difference));
    }
    if (s.num_shards != first.num_shards) {
      return absl::FailedPreconditionError(absl::StrCat(where, " is one of ", s.num_shards,
                                                        " shards, shard ", first.shard, " one of ",
                                                        first.num_shards));
    }
    if (s.shard < 0 || s.shard >= s.num_shards) {
      return absl::FailedPreconditionError(
          absl::StrCat(where, ": index outside 0..", s.num_shards - 1));
    }
    if (auto [it, fresh] = by_index.emplace(s.shard, &s); !fresh) {
      return absl::FailedPreconditionError(
          absl::StrCat("shard ", s.shard, " given twice: ", it->second->dir, " and ", s.dir));
    }
    for (int id : s.case_ids) {
      if (auto [it, fresh] = shard_of_case.emplace(id, s.shard); !fresh) {
        return absl::FailedPreconditionError(
            absl::StrCat("case ", id, " is in shards ", it->second, " and ", s.shard));
      }
    }
    models.insert(s.models.begin(), s.models.end());
  }
  std::vector<int> missing;
  for (int i = 0; i < first.num_shards; ++i) {
    if (!by_index.count(i)) missing.push_back(i);
  }
  if (!missing.empty()) {
    return absl::FailedPreconditionError(
        absl::StrCat("missing shards ", absl::StrJoin(missing, ","), " of ", first.num_shards));
  }
  if (models.size() > 1) {
    return absl::FailedPreconditionError(absl::StrCat(
        "the shards were answered by different sampler models: ", absl::StrJoin(models, ", ")));
  }
  for (int id : case_ids) {
    if (!shard_of_case.count(id)) {
      return absl::FailedPreconditionError(absl::StrCat("case ", id, " is in no shard"));
    }
  }
  if (shard_of_case.size() != case_ids.size()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "the shards hold ", shard_of_case.size(), " cases, the dataset's ", first.config.split,
        " split (limit ", first.config.limit, ") ", case_ids.size()));
  }
  return absl::OkStatus();
}

}  // namespace negrasp::eval
