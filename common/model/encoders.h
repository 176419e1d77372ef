#pragma once
// The two frozen-encoder roles of the generator (paper Sec. 3.1, Appendix "Model") behind small
// interfaces, so a TorchScript export of a real encoder (PartField, Qwen) replaces the project's
// own by configuration (EncoderSource.kind = "torchscript"):
//   * PointEncoder: object points -> patch tokens [B, M, D] (the geometry memory) and per-point
//     features [B, P, F] (the grounding service reuses them for part labels).
//   * TextEncoder:  word ids of the project's Tokenizer -> one hidden state per token [B, T, D].
//
//   ASSIGN_OR_RETURN(auto enc, MakePointEncoder(config.point));
//   ASSIGN_OR_RETURN(PointEncoding e, enc->Encode(points));   // points [1, P, 3] float32, m
//
// TorchScript contracts: a point module's forward(points [B, P, 3] float32) returns either the
// tokens or a tuple (tokens, point_features[, centers [B, M, 3]]); a text module's forward(ids [B,
// T] int64, valid [B, T] bool) returns [B, T, D]. Token widths must equal the configured widths.
// TorchScript encoders are never trained here; the builtin text encoder trains with the DiT
// (it has no pretrained prior to protect) and the builtin point encoder is pretrained on part
// segmentation, then frozen.
//
// Thread safety: Encode() may be called concurrently once training is over (eval mode).

#include <torch/types.h>

#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/model/model_config.h"

namespace negrasp::model {

class PatchPointEncoderImpl;
class TextTransformerImpl;

struct PointEncoding {
  torch::Tensor tokens;          // [B, M, D] patch tokens
  torch::Tensor point_features;  // [B, P, F]; undefined when the encoder has none
  torch::Tensor centers;         // [B, M, 3] patch centres (m); zeros when the encoder has none
};

class PointEncoder {
 public:
  virtual ~PointEncoder() = default;
  // points [B, P, 3] float32, metres, object frame. Runs without gradients.
  virtual absl::StatusOr<PointEncoding> Encode(const torch::Tensor& points) = 0;
  virtual int token_dim() const = 0;
  // The trainable builtin module (segmentation pretraining); nullptr for TorchScript.
  virtual PatchPointEncoderImpl* builtin() { return nullptr; }
  // Builtin weights; TorchScript encoders save nothing (their file is the checkpoint).
  virtual absl::Status Save(const std::string& path) const = 0;
  virtual absl::Status Load(const std::string& path) = 0;
};

class TextEncoder {
 public:
  virtual ~TextEncoder() = default;
  // ids [B, T] int64, valid [B, T] bool -> [B, T, dim()]. Gradients flow into a builtin encoder
  // while grad mode is on.
  virtual absl::StatusOr<torch::Tensor> Encode(const torch::Tensor& ids,
                                               const torch::Tensor& valid) = 0;
  virtual int dim() const = 0;
  virtual TextTransformerImpl* builtin() { return nullptr; }
  virtual absl::Status Save(const std::string& path) const = 0;
  virtual absl::Status Load(const std::string& path) = 0;
};

// Builds the encoder named by config.source. The builtin text encoder needs vocab_size > 0.
absl::StatusOr<std::unique_ptr<PointEncoder>> MakePointEncoder(const PointEncoderConfig& config);
absl::StatusOr<std::unique_ptr<TextEncoder>> MakeTextEncoder(const TextEncoderConfig& config);

// Deterministic choice of n indices from a cloud of p points: evenly strided when p >= n,
// cycled otherwise. Training and inference resample the same way.
std::vector<int64_t> ResampleIndices(int64_t p, int n);

}  // namespace negrasp::model
