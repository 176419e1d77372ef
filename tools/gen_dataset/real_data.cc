#include "tools/gen_dataset/real_data.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "common/geometry/mesh_io.h"
#include "common/instructions/instructions.h"
#include "common/ontology/ontology.h"
#include "common/status/status_macros.h"
#include "nlohmann/json.hpp"
#include "tools/gen_dataset/grasp_synth.h"
#include "tools/gen_dataset/neggrasp_builder.h"

namespace negrasp::gen_dataset {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// OakInk spellings (OakBase and Shape differ, docs/reference.md, Real data formats) -> ontology
// category.
const std::map<std::string, std::string>& OakInkCategoryTable() {
  static const std::map<std::string, std::string>* const kTable =
      new std::map<std::string, std::string>{
          {"mug", "mug"},
          {"knife", "knife"},
          {"teapot", "teapot"},
          {"hammer", "hammer"},
          {"bottle", "bottle"},
          {"cylinder_bottle", "bottle"},
          {"frying_pan", "frying_pan"},
          {"fryingpan", "frying_pan"},
          {"power_drill", "power_drill"},
          {"powerdrill", "power_drill"},
          {"hair_dryer", "hair_dryer"},
          {"hairdryer", "hair_dryer"},
          {"scissor", "scissors"},
          {"scissors", "scissors"},
          {"kettle", "kettle"},
          {"lotion_pump", "lotion_pump"},
          {"lotion", "lotion_pump"},
          {"trigger_sprayer", "spray_bottle"},
          {"spray_bottle", "spray_bottle"},
          {"headphones", "headphones"},
          {"headphone", "headphones"},
          {"eyeglasses", "eyeglasses"},
          {"screwdriver", "screwdriver"},
          {"wineglass", "wine_glass"},
          {"wine_glass", "wine_glass"},
          {"flashlight", "flashlight"},
          {"pen", "pen"},
          {"toothbrush", "toothbrush"},
          {"bowl", "bowl"},
          {"cup", "cup"},
      };
  return *kTable;
}

std::vector<Eigen::Vector3f> EstimateNormals(const std::vector<Eigen::Vector3f>& pts) {
  constexpr int kNeighbours = 12;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const auto& p : pts) centroid += p;
  if (!pts.empty()) centroid /= static_cast<float>(pts.size());
  std::vector<Eigen::Vector3f> normals(pts.size(), Eigen::Vector3f::UnitZ());
  std::vector<std::pair<float, int>> d(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    for (size_t j = 0; j < pts.size(); ++j) d[j] = {(pts[j] - pts[i]).squaredNorm(), (int)j};
    const int k = std::min<int>(kNeighbours, static_cast<int>(pts.size()));
    std::partial_sort(d.begin(), d.begin() + k, d.end());
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (int n = 0; n < k; ++n) mean += pts[d[n].second];
    mean /= static_cast<float>(k);
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (int n = 0; n < k; ++n) {
      const Eigen::Vector3f v = pts[d[n].second] - mean;
      cov += v * v.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig(cov);
    Eigen::Vector3f n = eig.eigenvectors().col(0);  // smallest eigenvalue
    if (n.dot(pts[i] - centroid) < 0.f) n = -n;
    normals[i] = n.normalized();
  }
  return normals;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string OntologyCategoryForOakInk(std::string_view oak_category) {
  const std::string key = ontology::NormalizeName(oak_category);
  const auto& table = OakInkCategoryTable();
  auto it = table.find(key);
  if (it != table.end()) return it->second;
  if (const ontology::CategorySpec* spec = ontology::FindCategory(key)) return spec->name;
  return "";
}

std::string OntologyPartName(std::string_view category, std::string_view oak_part_name) {
  const std::string key = ontology::NormalizeName(oak_part_name);
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr) return key;
  for (const auto& part : spec->parts) {
    if (part.name == key || ontology::NormalizeName(part.display) == key) return part.name;
  }
  for (const auto& part : spec->parts) {
    for (const auto& s : part.synonyms) {
      if (ontology::NormalizeName(s) == key) return part.name;
    }
  }
  // Already prefixed with the noun ("mug_handle") or not: never repeat the noun.
  if (key.rfind(spec->noun + "_", 0) == 0) return key;
  return spec->noun + "_" + key;
}

absl::StatusOr<dataset::ObjectRecord> LoadOakInkPartObject(const std::string& object_dir,
                                                           std::string_view oak_category,
                                                           const OakInkObjectOptions& options) {
  const std::string category = OntologyCategoryForOakInk(oak_category);
  if (category.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("OakInk category '", std::string(oak_category), "' has no ontology category"));
  }
  std::error_code ec;
  if (!fs::is_directory(object_dir, ec)) {
    return absl::NotFoundError(absl::StrCat("not a directory: ", object_dir));
  }
  std::vector<fs::path> plys;
  static const std::regex kPart("part_[0-9]+\\.ply");
  for (const auto& entry : fs::directory_iterator(object_dir)) {
    if (std::regex_match(entry.path().filename().string(), kPart)) plys.push_back(entry.path());
  }
  std::sort(plys.begin(), plys.end());
  if (plys.empty()) return absl::NotFoundError(absl::StrCat("no part_XX.ply in ", object_dir));

  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  std::vector<std::string> names;
  std::vector<Eigen::Vector3f> points, normals;
  std::vector<int> labels;
  bool all_normals = true;
  for (const fs::path& ply : plys) {
    fs::path meta = ply;
    meta.replace_extension(".json");
    const std::string text = ReadText(meta);
    if (text.empty()) return absl::NotFoundError(absl::StrCat("missing ", meta.string()));
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("name") || !j["name"].is_string()) {
      return absl::InvalidArgumentError(absl::StrCat(meta.string(), ": expected {\"name\": ...}"));
    }
    const std::string part = OntologyPartName(category, j["name"].get<std::string>());
    ASSIGN_OR_RETURN(geometry::PointCloud cloud, geometry::ReadPointCloud(ply.string()));
    auto it = std::find(names.begin(), names.end(), part);
    const int label = static_cast<int>(it - names.begin());
    if (it == names.end()) names.push_back(part);
    all_normals = all_normals && cloud.has_normals();
    for (size_t i = 0; i < cloud.points.size(); ++i) {
      points.push_back(cloud.points[i]);
      normals.push_back(cloud.has_normals() ? cloud.normals[i] : Eigen::Vector3f::UnitZ());
      labels.push_back(label);
    }
  }
  if (points.empty()) return absl::InvalidArgumentError(absl::StrCat(object_dir, ": no points"));
  // Ontology order for known parts, unknown ones after them.
  std::vector<std::string> ordered;
  if (spec != nullptr) {
    for (const auto& p : spec->parts) {
      if (std::find(names.begin(), names.end(), p.name) != names.end()) ordered.push_back(p.name);
    }
  }
  for (const auto& n : names) {
    if (std::find(ordered.begin(), ordered.end(), n) == ordered.end()) ordered.push_back(n);
  }
  std::vector<int> remap(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    remap[i] =
        static_cast<int>(std::find(ordered.begin(), ordered.end(), names[i]) - ordered.begin());
  }

  // Bounding-box centre to the origin.
  Eigen::Vector3f lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3f centre = 0.5f * (lo + hi);

  // Subsample without repetition (or resample with repetition when there are too few).
  std::mt19937_64 rng(options.seed ^ 0x0A1Cull);
  std::vector<int> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  std::vector<int> chosen;
  for (int k = 0; k < options.num_points; ++k) {
    chosen.push_back(k < static_cast<int>(order.size()) ? order[k] : order[rng() % order.size()]);
  }
  std::vector<Eigen::Vector3f> sub;
  for (int i : chosen) sub.push_back(points[i] - centre);
  const std::vector<Eigen::Vector3f> estimated =
      all_normals ? std::vector<Eigen::Vector3f>() : EstimateNormals(sub);

  dataset::ObjectRecord rec;
  rec.id = options.id.empty() ? fs::path(object_dir).filename().string() : options.id;
  if (rec.id.empty()) rec.id = fs::path(object_dir).parent_path().filename().string();
  rec.category = category;
  rec.part_names = ordered;
  rec.split = options.split;
  for (size_t k = 0; k < chosen.size(); ++k) {
    const Eigen::Vector3f& p = sub[k];
    const Eigen::Vector3f n = all_normals ? normals[chosen[k]].normalized() : estimated[k];
    rec.points.push_back({p.x(), p.y(), p.z()});
    rec.normals.push_back({n.x(), n.y(), n.z()});
    rec.labels.push_back(remap[labels[chosen[k]]]);
  }
  return rec;
}

absl::StatusOr<std::vector<DexGysRecord>> ParseDexGysJson(const std::string& text,
                                                          const std::string& name) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_array()) {
    return absl::InvalidArgumentError(absl::StrCat(name, ": expected a JSON list of records"));
  }
  std::vector<DexGysRecord> out;
  for (size_t i = 0; i < j.size(); ++i) {
    const json& r = j[i];
    auto bad = [&](const std::string& what) {
      return absl::InvalidArgumentError(absl::StrCat(name, " record ", i, ": ", what));
    };
    if (!r.is_object()) return bad("not an object");
    DexGysRecord rec;
    try {
      rec.cate_id = r.value("cate_id", 0);
      const json& id = r.at("obj_id");
      rec.obj_id = id.is_string() ? id.get<std::string>() : id.dump();
      rec.action_id = r.at("action_id").get<int>();
      const std::vector<double> g = r.at("dex_grasp").get<std::vector<double>>();
      if (g.size() != dataset::kPoseDim) {
        return bad(
            absl::StrCat("dex_grasp has ", g.size(), " values, expected ", dataset::kPoseDim));
      }
      for (int k = 0; k < dataset::kPoseDim; ++k) {
        if (!std::isfinite(g[k])) return bad("non-finite dex_grasp");
        rec.dex_grasp[k] = static_cast<float>(g[k]);
      }
      rec.guidance = r.value("guidance", std::string());
    } catch (const json::exception& e) {
      return bad(e.what());
    }
    if (rec.action_id < 1 || rec.action_id > 4) {
      return bad(absl::StrCat("action_id ", rec.action_id, " not in 1..4"));
    }
    out.push_back(std::move(rec));
  }
  return out;
}

std::string IntentForActionId(int action_id) {
  const auto& intents = instructions::Intents();
  if (action_id < 1 || action_id > static_cast<int>(intents.size())) return "";
  return intents[action_id - 1];
}

absl::Status AddDexGysRecords(const std::vector<DexGysRecord>& records, dataset::Dataset* ds,
                              DexGysConversion* report) {
  DexGysConversion local;
  // One recorder per object, built on first use.
  std::map<int, std::pair<std::unique_ptr<geometry::PointCloud>, std::unique_ptr<ContactRecorder>>>
      recorders;
  for (const DexGysRecord& r : records) {
    const int oi = ds->ObjectIndex(r.obj_id);
    if (oi < 0) {
      ++local.skipped_unknown_object;
      continue;
    }
    auto& slot = recorders[oi];
    if (!slot.second) {
      const dataset::ObjectRecord& o = ds->objects[oi];
      auto cloud = std::make_unique<geometry::PointCloud>();
      for (size_t i = 0; i < o.points.size(); ++i) {
        cloud->points.emplace_back(o.points[i][0], o.points[i][1], o.points[i][2]);
        cloud->normals.emplace_back(o.normals[i][0], o.normals[i][1], o.normals[i][2]);
        cloud->labels.push_back(o.labels[i]);
      }
      cloud->part_names = o.part_names;
      slot.second = std::make_unique<ContactRecorder>(*cloud);
      slot.first = std::move(cloud);
    }
    double pose[dataset::kPoseDim];
    for (int k = 0; k < dataset::kPoseDim; ++k) pose[k] = r.dex_grasp[k];
    dataset::GraspRecord g = slot.second->Measure(pose);
    g.object_id = r.obj_id;
    const int grasp_index = static_cast<int>(ds->grasps.size());
    dataset::InstructionRecord in;
    in.grasp_index = grasp_index;
    in.object_id = r.obj_id;
    in.text = r.guidance;
    in.kind = dataset::InstructionKind::kPositive;
    in.intent = IntentForActionId(r.action_id);
    for (int p : g.touched_parts) in.target_parts.push_back(ds->objects[oi].part_names[p]);
    ds->grasps.push_back(std::move(g));
    if (!in.text.empty()) ds->positives.push_back(std::move(in));
    ++local.grasps;
  }
  if (report != nullptr) *report = local;
  return absl::OkStatus();
}

absl::StatusOr<dataset::Dataset> ConvertRealData(const std::string& oakbase_dir,
                                                 const std::vector<std::string>& dexgys_json_paths,
                                                 const std::vector<std::string>& test_ids,
                                                 uint64_t seed, RealDataReport* report) {
  RealDataReport local;
  dataset::Dataset ds;
  std::error_code ec;
  if (!fs::is_directory(oakbase_dir, ec)) {
    return absl::NotFoundError(absl::StrCat("not a directory: ", oakbase_dir));
  }
  std::vector<fs::path> categories;
  for (const auto& e : fs::directory_iterator(oakbase_dir)) {
    if (e.is_directory()) categories.push_back(e.path());
  }
  std::sort(categories.begin(), categories.end());
  for (const fs::path& cat : categories) {
    if (OntologyCategoryForOakInk(cat.filename().string()).empty()) {
      ++local.skipped_categories;
      continue;
    }
    std::vector<fs::path> objects;
    for (const auto& e : fs::directory_iterator(cat)) {
      if (e.is_directory()) objects.push_back(e.path());
    }
    std::sort(objects.begin(), objects.end());
    for (const fs::path& obj : objects) {
      OakInkObjectOptions options;
      options.id = obj.filename().string();
      options.seed = seed;
      options.split = std::find(test_ids.begin(), test_ids.end(), options.id) != test_ids.end()
                          ? dataset::Split::kTest
                          : dataset::Split::kTrain;
      absl::StatusOr<dataset::ObjectRecord> rec =
          LoadOakInkPartObject(obj.string(), cat.filename().string(), options);
      if (rec.status().code() == absl::StatusCode::kNotFound) continue;  // no part files
      if (!rec.ok()) return rec.status();
      ds.objects.push_back(std::move(*rec));
      ++local.objects;
    }
  }
  for (const std::string& path : dexgys_json_paths) {
    const std::string text = ReadText(path);
    if (text.empty()) return absl::NotFoundError(absl::StrCat("cannot read ", path));
    ASSIGN_OR_RETURN(std::vector<DexGysRecord> records, ParseDexGysJson(text, path));
    DexGysConversion part;
    RETURN_IF_ERROR(AddDexGysRecords(records, &ds, &part));
    local.dexgys.grasps += part.grasps;
    local.dexgys.skipped_unknown_object += part.skipped_unknown_object;
  }
  // NegGrasp on the real grasps; the DexGYSNet guidance stays the positive instructions.
  std::vector<dataset::InstructionRecord> guidance = ds.positives;
  BuildOptions build;
  build.seed = seed;
  BuildInstructions(&ds, build);
  ds.positives = std::move(guidance);
  ds.manifest.seed = seed;
  ds.manifest.split = "object-level (test ids given to the converter)";
  ds.manifest.generator_json =
      json{{"tool", "negrasp-gen-dataset --convert-oakbase"},
           {"oakbase", oakbase_dir},
           {"dexgys", dexgys_json_paths},
           {"objects", local.objects},
           {"skipped_categories", local.skipped_categories},
           {"dexgys_grasps", local.dexgys.grasps},
           {"dexgys_skipped_unknown_object", local.dexgys.skipped_unknown_object}}
          .dump();
  RETURN_IF_ERROR(ds.Validate());
  if (report != nullptr) *report = local;
  return ds;
}

}  // namespace negrasp::gen_dataset
