#pragma once
// ModelConfig: every size of the grasp generator (the flow-matching DiT of paper Sec. 3.1 and
// Appendix "Model", plus its point and text encoders) and TrainConfig, the trainer's knobs.
// Presets `tiny` (tests), `small` (the shipped default, trains on 2 CPU cores in well under an
// hour) and `paper` (12 blocks, width 768, 12 heads). Both serialise to JSON so a checkpoint's
// config.json fully describes the network that reads its weights.
//
//   ASSIGN_OR_RETURN(ModelConfig config, ModelConfig::Preset("small"));
//   nlohmann::json j = config.ToJson();
//
// Also StateStats: the per-dimension mean and standard deviation of the 60-d state
// (docs/design.md, Model: the normalisation statistics are saved with the checkpoint).
//
// Not the network itself (dit.h, encoders.h) and free of torch, so cheap to include.

#include <array>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/hand/pose_layout.h"
#include "common/steering/state_codec.h"
#include "nlohmann/json.hpp"

namespace negrasp::model {

// State layout (paper Eq. 1): x = (x_g ∈ R^28, x_c ∈ R^{8×4}); slot s occupies dims
// [28 + 4s, 28 + 4s + 4): xyz (m, object frame) then occupancy. Its home is
// common/steering/state_codec.h; these are the model's names for it.
using steering::kGraspDim;
using steering::kStateDim;
inline constexpr int kNumSlots = steering::kNumContactSlots;
inline constexpr int kSlotDim = steering::kContactSlotDim;
inline constexpr int kNumTokens = 1 + kNumSlots;  // 9
static_assert(kGraspDim == hand::kPoseDim, "x_g is the ShadowHand grasp vector");
static_assert(kStateDim == kGraspDim + kNumSlots * kSlotDim, "x = (x_g, x_c), 60 floats");
// 17 ShadowHand links + "none" (Appendix "Model", output heads).
inline constexpr int kNumLinkClasses = hand::kNumLinks + 1;  // 18
inline constexpr int kNoLinkClass = hand::kNoLink;           // 17

// Index of slot `s`'s occupancy in the 60-d state.
constexpr int OccupancyDim(int slot) { return kGraspDim + kSlotDim * slot + 3; }
// Index of slot `s`'s coordinate `axis` (0..2) in the 60-d state.
constexpr int CoordinateDim(int slot, int axis) { return kGraspDim + kSlotDim * slot + axis; }

// Where an encoder comes from: the project's own network ("builtin") or a TorchScript file
// exported from a real encoder ("torchscript", path in `torchscript_path`).
struct EncoderSource {
  std::string kind = "builtin";
  std::string torchscript_path;
};

struct PointEncoderConfig {
  EncoderSource source;
  int num_points = 1024;  // points sampled from the object cloud before encoding
  int num_patches = 64;   // farthest-point-sampled patch centres = geometry tokens
  int patch_k = 32;       // kNN points per patch
  int width = 128;        // patch token width (output of the encoder)
  int layers = 2;         // self-attention layers among patches
  int heads = 4;
  int point_feature_dim = 64;  // per-point feature width (part segmentation, grounding)
  int num_part_classes = 0;    // global part vocabulary size (0: no segmentation head)
};

struct TextEncoderConfig {
  EncoderSource source;
  int width = 128;
  int layers = 2;
  int heads = 4;
  int max_tokens = 32;  // longer instructions are truncated
  int vocab_size = 0;   // filled from the tokenizer when the model is built
};

struct ModelConfig {
  std::string name = "small";
  int width = 160;  // DiT hidden width
  int depth = 4;    // DiT blocks
  int heads = 4;
  int mlp_ratio = 4;
  int time_frequency_dim = 128;  // sinusoidal features before the 2-layer SiLU MLP
  PointEncoderConfig point;
  TextEncoderConfig text;

  static absl::StatusOr<ModelConfig> Preset(const std::string& name);
  nlohmann::json ToJson() const;
  static absl::StatusOr<ModelConfig> FromJson(const nlohmann::json& j);
  // Checks divisibility of widths by heads and positive sizes.
  absl::Status Validate() const;
};

struct TrainConfig {
  int batch_size = 64;
  int steps = 6000;
  double lr = 2e-4;         // paper Sec. 4.2
  int warmup_steps = 1000;  // paper Sec. 4.2; scaled down for short runs
  double weight_decay = 0.01;
  double grad_clip = 1.0;
  double text_dropout = 0.15;  // Appendix "Model": text dropped to the null token
  // Loss weights grasp : coordinate : occupancy : link = 1 : 1 : 1 : 0.5 (Appendix "Model").
  double w_grasp = 1.0, w_coord = 1.0, w_occ = 1.0, w_link = 0.5;
  // Physics-aware auxiliary losses on the predicted clean grasp x̂₁ = x_t + (1 − t) v, through
  // the differentiable FK (as DexGYS does; tools/train/trainer.h): object points inside the hand
  // (w_penetration), occupied contact slots off the surface of the link they name
  // (w_slot_link), and off the object (w_slot_object), each in mm. 0 = off (the shipped
  // checkpoints up to session 3). The weights ramp linearly from 0 over physics_warmup_steps.
  double w_penetration = 0.0, w_slot_link = 0.0, w_slot_object = 0.0;
  int physics_warmup_steps = 1000;
  int physics_points = 256;   // object points per row that the penetration term sees
  int grasps_per_object = 2;  // batch = batch_size/grasps_per_object objects, shared geometry
  // Point encoder pretraining on part segmentation, then frozen.
  int seg_steps = 400;
  int seg_batch_objects = 8;
  double seg_lr = 1e-3;
  int val_every = 500;
  int val_batches = 4;
  int checkpoint_every = 1000;
  int log_every = 50;
  uint64_t seed = 0;

  static absl::StatusOr<TrainConfig> Preset(const std::string& name);
  nlohmann::json ToJson() const;
  static absl::StatusOr<TrainConfig> FromJson(const nlohmann::json& j);
};

// Per-dimension normalisation of the state: x_norm = (x − mean) / std.
struct StateStats {
  std::array<float, kStateDim> mean{};
  std::array<float, kStateDim> std{};

  // Identity statistics (mean 0, std 1).
  static StateStats Identity();
  nlohmann::json ToJson() const;
  static absl::StatusOr<StateStats> FromJson(const nlohmann::json& j);
};

}  // namespace negrasp::model
