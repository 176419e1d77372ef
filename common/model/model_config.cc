#include "common/model/model_config.h"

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

}  // namespace

absl::StatusOr<ModelConfig> ModelConfig::Preset(const std::string& name) {
  ModelConfig c;
  c.name = name;
  if (name == "tiny") {
    c.width = 64;
    c.depth = 2;
    c.heads = 4;
    c.time_frequency_dim = 32;
    c.point = PointEncoderConfig{};
    c.point.num_points = 256;
    c.point.num_patches = 16;
    c.point.patch_k = 16;
    c.point.width = 32;
    c.point.layers = 1;
    c.point.heads = 2;
    c.point.point_feature_dim = 32;
    c.text.width = 32;
    c.text.layers = 1;
    c.text.heads = 2;
    c.text.max_tokens = 24;
  } else if (name == "small") {
    c.width = 160;
    c.depth = 4;
    c.heads = 4;
    c.time_frequency_dim = 128;
    c.point.num_points = 1024;
    c.point.num_patches = 64;
    c.point.patch_k = 32;
    c.point.width = 128;
    c.point.layers = 2;
    c.point.heads = 4;
    c.point.point_feature_dim = 64;
    c.text.width = 128;
    c.text.layers = 2;
    c.text.heads = 4;
    c.text.max_tokens = 32;
  } else if (name == "paper") {
    // Sec. 4.2 / Appendix "Model": 12 blocks, width 768, 12 heads, MLP ratio 4, 768 geometry
    // tokens from 10,000 points.
    c.width = 768;
    c.depth = 12;
    c.heads = 12;
    c.time_frequency_dim = 768;
    c.point.num_points = 10000;
    c.point.num_patches = 768;
    c.point.patch_k = 32;
    c.point.width = 256;
    c.point.layers = 2;
    c.point.heads = 8;
    c.point.point_feature_dim = 128;
    c.text.width = 256;
    c.text.layers = 2;
    c.text.heads = 8;
    c.text.max_tokens = 48;
  } else {
    return absl::InvalidArgumentError(
        absl::StrCat("unknown model preset '", name, "' (expected tiny, small or paper)"));
  }
  RETURN_IF_ERROR(c.Validate());
  return c;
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
  return json{
      {"name", name},
      {"width", width},
      {"depth", depth},
      {"heads", heads},
      {"mlp_ratio", mlp_ratio},
      {"time_frequency_dim", time_frequency_dim},
      {"point",
       {{"source", EncoderSourceToJson(point.source)},
        {"num_points", point.num_points},
        {"num_patches", point.num_patches},
        {"patch_k", point.patch_k},
        {"width", point.width},
        {"layers", point.layers},
        {"heads", point.heads},
        {"point_feature_dim", point.point_feature_dim},
        {"num_part_classes", point.num_part_classes}}},
      {"text",
       {{"source", EncoderSourceToJson(text.source)},
        {"width", text.width},
        {"layers", text.layers},
        {"heads", text.heads},
        {"max_tokens", text.max_tokens},
        {"vocab_size", text.vocab_size}}},
  };
}

absl::StatusOr<ModelConfig> ModelConfig::FromJson(const json& j) {
  try {
    ModelConfig c;
    c.name = j.at("name").get<std::string>();
    c.width = j.at("width").get<int>();
    c.depth = j.at("depth").get<int>();
    c.heads = j.at("heads").get<int>();
    c.mlp_ratio = j.value("mlp_ratio", 4);
    c.time_frequency_dim = j.at("time_frequency_dim").get<int>();
    const json& p = j.at("point");
    if (p.contains("source")) c.point.source = EncoderSourceFromJson(p.at("source"));
    c.point.num_points = p.at("num_points").get<int>();
    c.point.num_patches = p.at("num_patches").get<int>();
    c.point.patch_k = p.at("patch_k").get<int>();
    c.point.width = p.at("width").get<int>();
    c.point.layers = p.at("layers").get<int>();
    c.point.heads = p.at("heads").get<int>();
    c.point.point_feature_dim = p.at("point_feature_dim").get<int>();
    c.point.num_part_classes = p.value("num_part_classes", 0);
    const json& t = j.at("text");
    if (t.contains("source")) c.text.source = EncoderSourceFromJson(t.at("source"));
    c.text.width = t.at("width").get<int>();
    c.text.layers = t.at("layers").get<int>();
    c.text.heads = t.at("heads").get<int>();
    c.text.max_tokens = t.at("max_tokens").get<int>();
    c.text.vocab_size = t.value("vocab_size", 0);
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
  return json{{"batch_size", batch_size},
              {"steps", steps},
              {"lr", lr},
              {"warmup_steps", warmup_steps},
              {"weight_decay", weight_decay},
              {"grad_clip", grad_clip},
              {"text_dropout", text_dropout},
              {"w_grasp", w_grasp},
              {"w_coord", w_coord},
              {"w_occ", w_occ},
              {"w_link", w_link},
              {"w_penetration", w_penetration},
              {"w_slot_link", w_slot_link},
              {"w_slot_object", w_slot_object},
              {"physics_warmup_steps", physics_warmup_steps},
              {"physics_points", physics_points},
              {"grasps_per_object", grasps_per_object},
              {"seg_steps", seg_steps},
              {"seg_batch_objects", seg_batch_objects},
              {"seg_lr", seg_lr},
              {"val_every", val_every},
              {"val_batches", val_batches},
              {"checkpoint_every", checkpoint_every},
              {"log_every", log_every},
              {"seed", seed}};
}

absl::StatusOr<TrainConfig> TrainConfig::FromJson(const json& j) {
  try {
    TrainConfig c;
    c.batch_size = j.value("batch_size", c.batch_size);
    c.steps = j.value("steps", c.steps);
    c.lr = j.value("lr", c.lr);
    c.warmup_steps = j.value("warmup_steps", c.warmup_steps);
    c.weight_decay = j.value("weight_decay", c.weight_decay);
    c.grad_clip = j.value("grad_clip", c.grad_clip);
    c.text_dropout = j.value("text_dropout", c.text_dropout);
    c.w_grasp = j.value("w_grasp", c.w_grasp);
    c.w_coord = j.value("w_coord", c.w_coord);
    c.w_occ = j.value("w_occ", c.w_occ);
    c.w_link = j.value("w_link", c.w_link);
    c.w_penetration = j.value("w_penetration", c.w_penetration);
    c.w_slot_link = j.value("w_slot_link", c.w_slot_link);
    c.w_slot_object = j.value("w_slot_object", c.w_slot_object);
    c.physics_warmup_steps = j.value("physics_warmup_steps", c.physics_warmup_steps);
    c.physics_points = j.value("physics_points", c.physics_points);
    c.grasps_per_object = j.value("grasps_per_object", c.grasps_per_object);
    c.seg_steps = j.value("seg_steps", c.seg_steps);
    c.seg_batch_objects = j.value("seg_batch_objects", c.seg_batch_objects);
    c.seg_lr = j.value("seg_lr", c.seg_lr);
    c.val_every = j.value("val_every", c.val_every);
    c.val_batches = j.value("val_batches", c.val_batches);
    c.checkpoint_every = j.value("checkpoint_every", c.checkpoint_every);
    c.log_every = j.value("log_every", c.log_every);
    c.seed = j.value("seed", c.seed);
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
