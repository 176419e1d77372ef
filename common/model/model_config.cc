#include "common/model/model_config.h"

#include <type_traits>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/status/status_macros.h"

namespace negrasp::model {
namespace {

using nlohmann::json;

json EncoderSourceToJson(const EncoderSource& s) {
  return json{{"kind", s.kind}, {"torchscript_path", s.torchscript_path}};
}

EncoderSource EncoderSourceFromJson(const json& j) {
  EncoderSource s;
  s.kind = j.value("kind", s.kind);
  s.torchscript_path = j.value("torchscript_path", s.torchscript_path);
  return s;
}

// Every int field of the encoders and the DiT, in one list for ToJson and FromJson: v(key, field,
// required). A required field must be in the JSON; an optional one keeps its default when absent.
template <typename Point, typename Visitor>
void VisitPointFields(Point& p, Visitor&& v) {
  v("num_points", p.num_points, true);
  v("num_patches", p.num_patches, true);
  v("patch_k", p.patch_k, true);
  v("width", p.width, true);
  v("layers", p.layers, true);
  v("heads", p.heads, true);
  v("point_feature_dim", p.point_feature_dim, true);
  v("num_part_classes", p.num_part_classes, false);
}

template <typename Text, typename Visitor>
void VisitTextFields(Text& t, Visitor&& v) {
  v("width", t.width, true);
  v("layers", t.layers, true);
  v("heads", t.heads, true);
  v("max_tokens", t.max_tokens, true);
  v("vocab_size", t.vocab_size, false);
}

template <typename Model, typename Visitor>
void VisitModelFields(Model& m, Visitor&& v) {
  v("width", m.width, true);
  v("depth", m.depth, true);
  v("heads", m.heads, true);
  v("mlp_ratio", m.mlp_ratio, false);
  v("time_frequency_dim", m.time_frequency_dim, true);
}

// TrainConfig's fields, all optional: v(key, field).
template <typename Train, typename Visitor>
void VisitTrainFields(Train& c, Visitor&& v) {
  v("batch_size", c.batch_size);
  v("steps", c.steps);
  v("lr", c.lr);
  v("warmup_steps", c.warmup_steps);
  v("weight_decay", c.weight_decay);
  v("grad_clip", c.grad_clip);
  v("text_dropout", c.text_dropout);
  v("w_grasp", c.w_grasp);
  v("w_coord", c.w_coord);
  v("w_occ", c.w_occ);
  v("w_link", c.w_link);
  v("w_penetration", c.w_penetration);
  v("w_slot_link", c.w_slot_link);
  v("w_slot_object", c.w_slot_object);
  v("physics_warmup_steps", c.physics_warmup_steps);
  v("physics_points", c.physics_points);
  v("grasps_per_object", c.grasps_per_object);
  v("seg_steps", c.seg_steps);
  v("seg_batch_objects", c.seg_batch_objects);
  v("seg_lr", c.seg_lr);
  v("val_every", c.val_every);
  v("val_batches", c.val_batches);
  v("checkpoint_every", c.checkpoint_every);
  v("log_every", c.log_every);
  v("seed", c.seed);
}

// Writes visited fields into `out`.
auto FieldWriter(json* out) {
  return [out](const char* key, const auto& value, bool = true) { (*out)[key] = value; };
}

// Reads visited fields from `in`; json::exception for a missing required field or a wrong type.
auto FieldReader(const json& in) {
  return [&in](const char* key, auto& value, bool required = false) {
    using T = std::decay_t<decltype(value)>;
    value = required ? in.at(key).get<T>() : in.value(key, value);
  };
}

// A model preset's sizes; the encoders' sources stay builtin.
struct ModelSizes {
  const char* name;
  int width, depth, heads, time_frequency_dim;
  int point_points, point_patches, point_patch_k, point_width, point_layers, point_heads,
      point_feature_dim;
  int text_width, text_layers, text_heads, text_max_tokens;
};

constexpr ModelSizes kModelPresets[] = {
    // name, DiT: width depth heads time_frequency_dim; point encoder: num_points num_patches
    // patch_k width layers heads point_feature_dim; text encoder: width layers heads max_tokens.
    {"tiny", 64, 2, 4, 32, 256, 16, 16, 32, 1, 2, 32, 32, 1, 2, 24},
    {"small", 160, 4, 4, 128, 1024, 64, 32, 128, 2, 4, 64, 128, 2, 4, 32},
    // Sec. 4.2 / Appendix "Model": 12 blocks, width 768, 12 heads, MLP ratio 4, 768 geometry
    // tokens from 10,000 points.
    {"paper", 768, 12, 12, 768, 10000, 768, 32, 256, 2, 8, 128, 256, 2, 8, 48},
};

}  // namespace

absl::StatusOr<ModelConfig> ModelConfig::Preset(const std::string& name) {
  for (const ModelSizes& p : kModelPresets) {
    if (name != p.name) continue;
    ModelConfig c;
    c.name = name;
    c.width = p.width;
    c.depth = p.depth;
    c.heads = p.heads;
    c.time_frequency_dim = p.time_frequency_dim;
    c.point.num_points = p.point_points;
    c.point.num_patches = p.point_patches;
    c.point.patch_k = p.point_patch_k;
    c.point.width = p.point_width;
    c.point.layers = p.point_layers;
    c.point.heads = p.point_heads;
    c.point.point_feature_dim = p.point_feature_dim;
    c.text.width = p.text_width;
    c.text.layers = p.text_layers;
    c.text.heads = p.text_heads;
    c.text.max_tokens = p.text_max_tokens;
    RETURN_IF_ERROR(c.Validate());
    return c;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown model preset '", name, "' (expected tiny, small or paper)"));
}

absl::Status ModelConfig::Validate() const {
  auto positive = [](int v, const char* what) -> absl::Status {
    if (v <= 0) return absl::InvalidArgumentError(absl::StrCat(what, " must be > 0, got ", v));
    return absl::OkStatus();
  };
  RETURN_IF_ERROR(positive(width, "width"));
  RETURN_IF_ERROR(positive(depth, "depth"));
  RETURN_IF_ERROR(positive(heads, "heads"));
  RETURN_IF_ERROR(positive(mlp_ratio, "mlp_ratio"));
  RETURN_IF_ERROR(positive(time_frequency_dim, "time_frequency_dim"));
  RETURN_IF_ERROR(positive(point.num_points, "point.num_points"));
  RETURN_IF_ERROR(positive(point.num_patches, "point.num_patches"));
  RETURN_IF_ERROR(positive(point.patch_k, "point.patch_k"));
  RETURN_IF_ERROR(positive(point.width, "point.width"));
  RETURN_IF_ERROR(positive(text.width, "text.width"));
  RETURN_IF_ERROR(positive(text.max_tokens, "text.max_tokens"));
  if (width % heads != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("width ", width, " is not divisible by heads ", heads));
  }
  if (time_frequency_dim % 2 != 0) {
    return absl::InvalidArgumentError("time_frequency_dim must be even");
  }
  if (point.source.kind == "builtin" && point.width % point.heads != 0) {
    return absl::InvalidArgumentError("point.width is not divisible by point.heads");
  }
  if (text.source.kind == "builtin" && text.width % text.heads != 0) {
    return absl::InvalidArgumentError("text.width is not divisible by text.heads");
  }
  for (const EncoderSource* s : {&point.source, &text.source}) {
    if (s->kind != "builtin" && s->kind != "torchscript") {
      return absl::InvalidArgumentError(
          absl::StrCat("encoder kind '", s->kind, "' (expected builtin or torchscript)"));
    }
    if (s->kind == "torchscript" && s->torchscript_path.empty()) {
      return absl::InvalidArgumentError("torchscript encoder needs torchscript_path");
    }
  }
  return absl::OkStatus();
}

json ModelConfig::ToJson() const {
  json j{{"name", name}};
  VisitModelFields(*this, FieldWriter(&j));
  json p{{"source", EncoderSourceToJson(point.source)}};
  VisitPointFields(point, FieldWriter(&p));
  json t{{"source", EncoderSourceToJson(text.source)}};
  VisitTextFields(text, FieldWriter(&t));
  j["point"] = std::move(p);
  j["text"] = std::move(t);
  return j;
}

absl::StatusOr<ModelConfig> ModelConfig::FromJson(const json& j) {
  try {
    ModelConfig c;
    c.name = j.at("name").get<std::string>();
    VisitModelFields(c, FieldReader(j));
    const json& p = j.at("point");
    if (p.contains("source")) c.point.source = EncoderSourceFromJson(p.at("source"));
    VisitPointFields(c.point, FieldReader(p));
    const json& t = j.at("text");
    if (t.contains("source")) c.text.source = EncoderSourceFromJson(t.at("source"));
    VisitTextFields(c.text, FieldReader(t));
    RETURN_IF_ERROR(c.Validate());
    return c;
  } catch (const json::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("bad model config JSON: ", e.what()));
  }
}

absl::StatusOr<TrainConfig> TrainConfig::Preset(const std::string& name) {
  TrainConfig c;
  if (name == "tiny") {
    c.batch_size = 16;
    c.steps = 300;
    c.lr = 2e-3;  // short runs need a larger step than the paper's 2e-4
    c.warmup_steps = 20;
    c.seg_steps = 60;
    c.seg_batch_objects = 4;
    c.val_every = 100;
    c.val_batches = 1;
    c.checkpoint_every = 0;
    c.log_every = 50;
  } else if (name == "small") {
    c.batch_size = 64;
    c.steps = 6000;
    c.lr = 5e-4;
    c.warmup_steps = 300;
    c.seg_steps = 400;
    c.seg_batch_objects = 8;
    c.val_every = 500;
    c.val_batches = 4;
    c.checkpoint_every = 1000;
  } else if (name == "paper") {
    c.batch_size = 192;  // Sec. 4.2
    c.steps = 100000;
    c.lr = 2e-4;
    c.warmup_steps = 1000;
  } else {
    return absl::InvalidArgumentError(absl::StrCat("unknown train preset '", name, "'"));
  }
  return c;
}

json TrainConfig::ToJson() const {
  json j = json::object();
  VisitTrainFields(*this, FieldWriter(&j));
  return j;
}

absl::StatusOr<TrainConfig> TrainConfig::FromJson(const json& j) {
  try {
    TrainConfig c;
    VisitTrainFields(c, FieldReader(j));
    return c;
  } catch (const json::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("bad train config JSON: ", e.what()));
  }
}

StateStats StateStats::Identity() {
  StateStats s;
  s.mean.fill(0.f);
  s.std.fill(1.f);
  return s;
}

json StateStats::ToJson() const {
  return json{{"mean", std::vector<float>(mean.begin(), mean.end())},
              {"std", std::vector<float>(std.begin(), std.end())}};
}

absl::StatusOr<StateStats> StateStats::FromJson(const json& j) {
  try {
    auto m = j.at("mean").get<std::vector<float>>();
    auto s = j.at("std").get<std::vector<float>>();
    if (m.size() != kStateDim || s.size() != kStateDim) {
      return absl::InvalidArgumentError(
          absl::StrCat("state stats need ", kStateDim, " dims, got ", m.size(), "/", s.size()));
    }
    StateStats out;
    for (int i = 0; i < kStateDim; ++i) {
      if (!(s[i] > 0.f)) {
        return absl::InvalidArgumentError(absl::StrCat("state std[", i, "] must be > 0"));
      }
      out.mean[i] = m[i];
      out.std[i] = s[i];
    }
    return out;
  } catch (const json::exception& e) {
    return absl::InvalidArgumentError(absl::StrCat("bad state stats JSON: ", e.what()));
  }
}

}  // namespace negrasp::model
