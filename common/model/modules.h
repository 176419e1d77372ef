#pragma once
// The torch::nn modules of the grasp generator (paper Sec. 3.1, Appendix "Model"):
//   * PatchPointEncoder  — part-aware point encoder (PartField's role): FPS patch centres, kNN
//     groups, a mini-PointNet per patch, self-attention among patches → patch tokens, and
//     per-point features with a part-segmentation head;
//   * TextTransformer    — small transformer over the project's word-level tokenizer;
//   * FlowDiT            — adaLN-zero DiT over the 9 state tokens with cross-attention into
//     [text ; geometry] memory, with a training path (batched memories) and an inference path
//     (CachedMemory: K/V computed once per request, contiguous, particles folded into queries).
//
// Internal to common/model and tools/train: this header pulls in <torch/torch.h>, so keep it out
// of widely included headers. Modules throw c10::Error like every torch module; the public
// wrappers (encoders.h, grasp_generator.h) turn those into absl::Status.

#include <torch/torch.h>

#include <vector>

#include "common/model/model_config.h"

namespace negrasp::model {

// Object coordinates are scaled by this before entering a network: objects are ~0.05–0.3 m.
inline constexpr float kCoordinateScale = 10.f;       // 1 / 0.1 m
inline constexpr float kLocalCoordinateScale = 30.f;  // patch offsets, 1 / (≈3.3 cm)

// Pre-LayerNorm transformer encoder block (self-attention + GELU MLP) with a key padding mask.
class EncoderBlockImpl : public torch::nn::Module {
 public:
  EncoderBlockImpl(int dim, int heads);
  // x [B, L, D]; valid [B, L] bool (true = real token) or undefined for none. -> [B, L, D]
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& valid);

 private:
  int dim_, heads_;
  torch::nn::LayerNorm ln1_{nullptr}, ln2_{nullptr};
  torch::nn::Linear qkv_{nullptr}, out_{nullptr}, fc1_{nullptr}, fc2_{nullptr};
};
TORCH_MODULE(EncoderBlock);

// Result of grouping a batch of clouds into patches (no gradients; pure index work).
struct PatchGroups {
  torch::Tensor centers;     // [B, M, 3] patch centres (m)
  torch::Tensor neighbours;  // [B, M, k] int64 point indices of each patch
  torch::Tensor interp_idx;  // [B, P, 3] int64 the 3 nearest patch centres of each point
  torch::Tensor interp_w;    // [B, P, 3] inverse-distance weights (rows sum to 1)
};

// Deterministic farthest-point sampling (first centre = the point farthest from the centroid)
// and kNN grouping. points [B, P, 3].
PatchGroups GroupPatches(const torch::Tensor& points, int num_patches, int k);

struct PointEncoderOutput {
  torch::Tensor tokens;          // [B, M, width] patch tokens
  torch::Tensor centers;         // [B, M, 3]
  torch::Tensor point_features;  // [B, P, point_feature_dim]
};

class PatchPointEncoderImpl : public torch::nn::Module {
 public:
  explicit PatchPointEncoderImpl(const PointEncoderConfig& config);
  // points [B, P, 3] metres, object frame.
  PointEncoderOutput forward(const torch::Tensor& points);
  // With precomputed groups (training reuses them).
  PointEncoderOutput Forward(const torch::Tensor& points, const PatchGroups& groups);
  // point_features [B, P, F] -> part logits [B, P, num_part_classes].
  torch::Tensor SegmentationLogits(const torch::Tensor& point_features);
  const PointEncoderConfig& config() const { return config_; }

 private:
  PointEncoderConfig config_;
  torch::nn::Sequential local_mlp_{nullptr}, center_mlp_{nullptr}, point_mlp_{nullptr},
      fuse_mlp_{nullptr};
  std::vector<EncoderBlock> blocks_;
  torch::nn::LayerNorm final_ln_{nullptr};
  torch::nn::Linear seg_head_{nullptr};
};
TORCH_MODULE(PatchPointEncoder);

class TextTransformerImpl : public torch::nn::Module {
 public:
  explicit TextTransformerImpl(const TextEncoderConfig& config);
  // ids [B, T] int64, valid [B, T] bool -> [B, T, width]
  torch::Tensor forward(const torch::Tensor& ids, const torch::Tensor& valid);
  int embed_dim() const { return config_.width; }

 private:
  TextEncoderConfig config_;
  torch::nn::Embedding embed_{nullptr}, position_{nullptr};
  std::vector<EncoderBlock> blocks_;
  torch::nn::LayerNorm final_ln_{nullptr};
};
TORCH_MODULE(TextTransformer);

// Cross-attention keys/values of one prompt's memory [text_p ; geometry] for every block, stored
// contiguous in the layout the inference bmm reads directly (docs/design.md, Sampler speed).
struct PromptMemory {
  std::vector<torch::Tensor> keys_t;  // per block [H, dh, L] (already transposed, contiguous)
  std::vector<torch::Tensor> values;  // per block [H, L, dh]
  int length = 0;                     // L = text tokens + geometry tokens
};

// Everything a request's sampling loop needs from the conditioning: one PromptMemory per prompt
// (index = prompt id used in prompt_of_row). All prompts share the geometry tokens' projection,
// computed once.
struct CachedMemory {
  std::vector<PromptMemory> prompts;
};

struct DiTOutput {
  torch::Tensor velocity;     // [N, 60] (normalised state units per unit flow time)
  torch::Tensor link_logits;  // [N, 8, 18]
};

class FlowDiTImpl;

// One adaLN-zero block: self-attention, cross-attention, MLP, each modulated by shift/scale and
// gated (gates zero-initialised so every block starts as the identity).
class DiTBlockImpl : public torch::nn::Module {
 public:
  DiTBlockImpl(int width, int heads, int mlp_ratio);
  // c [B or 1, W] conditioning (time embedding) -> modulation [B or 1, 9, W].
  torch::Tensor Modulation(const torch::Tensor& c);
  // Training path: x [B, 9, W]; memory K/V [B, H, L, dh]; valid [B, L].
  torch::Tensor ForwardBatched(const torch::Tensor& x, const torch::Tensor& mod,
                               const torch::Tensor& k, const torch::Tensor& v,
                               const torch::Tensor& valid);
  // Inference path: rows grouped by prompt, groups[i] = (prompt id, row indices [n] int64 or
  // an undefined tensor for "all rows"); prompt memories are unpadded.
  torch::Tensor ForwardCached(const torch::Tensor& x, const torch::Tensor& mod,
                              const CachedMemory& memory, int block,
                              const std::vector<std::pair<int, torch::Tensor>>& groups);
  // memory [B, L, W] -> K, V each [B, H, L, dh] (contiguous).
  std::pair<torch::Tensor, torch::Tensor> MemoryKV(const torch::Tensor& memory);

 private:
  friend class FlowDiTImpl;
  torch::Tensor SelfAttention(const torch::Tensor& h);
  int width_, heads_;
  torch::nn::LayerNorm ln1_{nullptr}, ln2_{nullptr}, ln3_{nullptr};
  torch::nn::Linear ada_{nullptr}, qkv_{nullptr}, self_out_{nullptr}, q_{nullptr}, kv_{nullptr},
      cross_out_{nullptr}, fc1_{nullptr}, fc2_{nullptr};
};
TORCH_MODULE(DiTBlock);

class FlowDiTImpl : public torch::nn::Module {
 public:
  // text_dim / geometry_dim: widths of the encoder outputs the memory projections read.
  FlowDiTImpl(const ModelConfig& config, int text_dim, int geometry_dim);

  // Training path. x [B, 60] normalised state, t [B]; text [B, T, text_dim] with valid [B, T];
  // drop_text [B] bool (replace the text by the learned null token, CFG); geometry
  // [U, M, geometry_dim + 3] for the U distinct objects of the batch, each row a patch token
  // followed by its centre (m); object_of_row [B] int64.
  DiTOutput forward(const torch::Tensor& x, const torch::Tensor& t, const torch::Tensor& text,
                    const torch::Tensor& text_valid, const torch::Tensor& drop_text,
                    const torch::Tensor& geometry, const torch::Tensor& object_of_row);

  // Inference: geometry [M, geometry_dim + 3] (tokens ; centres); texts[p] = [T_p, text_dim], or an
  // undefined tensor for the null token. Computes every block's K/V once.
  CachedMemory PrepareMemory(const torch::Tensor& geometry,
                             const std::vector<torch::Tensor>& texts);
  // x [N, 60]; one flow time t for all rows; prompt_of_row[i] indexes memory.prompts.
  DiTOutput Velocity(const torch::Tensor& x, float t, const CachedMemory& memory,
                     const std::vector<int>& prompt_of_row);
  // The same with each row at its own flow time t_of_row[i] (rows of concurrent requests batched
  // together). The modulation is computed once per distinct time and gathered per row.
  DiTOutput VelocityPerRowTime(const torch::Tensor& x, const std::vector<float>& t_of_row,
                               const CachedMemory& memory, const std::vector<int>& prompt_of_row);

  const ModelConfig& config() const { return config_; }

 private:
  torch::Tensor TimeEmbedding(const torch::Tensor& t);  // t [B] -> [B, W]
  // Rows grouped by prompt for ForwardCached.
  static std::vector<std::pair<int, torch::Tensor>> PromptGroups(
      int64_t n, const CachedMemory& memory, const std::vector<int>& prompt_of_row);
  // [.., M, geometry_dim + 3] -> [.., M, W]: projected tokens + centre embedding + modality.
  torch::Tensor GeometryMemory(const torch::Tensor& geometry);
  torch::Tensor EmbedState(const torch::Tensor& x);  // [B, 60] -> [B, 9, W]
  DiTOutput Heads(const torch::Tensor& h, const torch::Tensor& c);

  ModelConfig config_;
  torch::nn::Linear in_grasp_{nullptr}, in_slot_{nullptr};
  torch::Tensor positions_;  // [9, W]
  torch::nn::Sequential time_mlp_{nullptr};
  torch::nn::LayerNorm text_ln_{nullptr}, geo_ln_{nullptr};
  torch::nn::Linear text_proj_{nullptr}, geo_proj_{nullptr};
  // Embeds each geometry token's patch centre so cross-attention can read absolute positions
  // (contact coordinates are positions on the object).
  torch::nn::Sequential geo_pos_{nullptr};
  int geometry_dim_ = 0;
  torch::Tensor modality_;   // [2, W]: 0 text, 1 geometry
  torch::Tensor null_text_;  // [1, W] learned null-text token (CFG)
  std::vector<DiTBlock> blocks_;
  torch::nn::LayerNorm final_ln_{nullptr};
  torch::nn::Linear final_ada_{nullptr}, grasp_head_{nullptr}, contact_head_{nullptr},
      link_head_{nullptr};
};
TORCH_MODULE(FlowDiT);

}  // namespace negrasp::model
