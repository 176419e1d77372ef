#pragma once
// GraspGenerator: a loaded checkpoint ready to sample — the flow-matching DiT of paper Sec. 3.1
// with its point encoder, text encoder, tokenizer and state normalisation statistics. The sampler
// service loads one per process and, for every request, prepares the conditioning once and then
// asks for velocities at every step:
//
//   ASSIGN_OR_RETURN(auto gen, GraspGenerator::Load("/work/main/models/small"));
//   ASSIGN_OR_RETURN(auto memory, gen->PrepareMemory(points /*[P,3] m*/, {prompt_a, prompt_b}));
//   ASSIGN_OR_RETURN(auto out, gen->Velocity(x /*[N,60] normalised*/, t, *memory,
//                                            prompt_of_row /*0 = A, 1 = B*/));
//
// PrepareMemory encodes the geometry once, encodes each prompt, and computes every block's
// cross-attention keys/values once, contiguous (docs/design.md, Sampler speed); Velocity then
// runs all rows (particles under A and under B) in one batched forward with the particles of a
// prompt folded into the query axis, and one adaLN modulation per call (it depends only on t). An
// empty prompt string selects the learned null-text token (unconditional, CFG).
//
// The state is the model's normalised space (x − mean) / std; stats() gives the 60 pairs for the
// steering's StateCodec. Checkpoint directory: config.json (model config, tokenizer vocabulary,
// state statistics, training metadata), dit.pt, point_encoder.pt, text_encoder.pt.
//
// Thread safety: after Load/Create, all const methods may be called concurrently (inference runs
// under NoGradGuard and touches no module state). Not thread-safe while being trained.

#include <torch/types.h>

#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/model/encoders.h"
#include "common/model/model_config.h"
#include "common/model/tokenizer.h"
#include "nlohmann/json.hpp"

namespace negrasp::model {

class FlowDiTImpl;
struct CachedMemory;

struct VelocityOutput {
  torch::Tensor velocity;     // [N, 60] d x / d t in normalised units
  torch::Tensor link_logits;  // [N, 8, 18]
};

class GraspGenerator {
 public:
  // A freshly initialised (untrained) generator; its velocity is exactly zero everywhere.
  // config.text.vocab_size is taken from `tokenizer`.
  static absl::StatusOr<std::unique_ptr<GraspGenerator>> Create(ModelConfig config,
                                                                Tokenizer tokenizer,
                                                                StateStats stats);
  // Reads a checkpoint directory written by Save().
  static absl::StatusOr<std::unique_ptr<GraspGenerator>> Load(const std::string& dir);
  // Writes config.json (+ `metadata` under "training") and the three weight files.
  absl::Status Save(const std::string& dir, const nlohmann::json& metadata = {}) const;

  ~GraspGenerator();
  GraspGenerator(const GraspGenerator&) = delete;
  GraspGenerator& operator=(const GraspGenerator&) = delete;

  // points [P, 3] float32 m -> resampled [num_points, 3] (ResampleIndices) -> geometry rows
  // [M, D + 3]: each patch token followed by its patch centre (m), the DiT's geometry input.
  absl::StatusOr<torch::Tensor> GeometryTokens(const torch::Tensor& points) const;
  // Per-point part-aware features of every given point, [P, F] (the grounding service's input).
  absl::StatusOr<torch::Tensor> PointFeatures(const torch::Tensor& points) const;

  // Conditioning for one request. prompts[i] is prompt id i; "" = null token.
  absl::StatusOr<std::shared_ptr<const CachedMemory>> PrepareMemory(
      const torch::Tensor& points, const std::vector<std::string>& prompts) const;
  absl::StatusOr<std::shared_ptr<const CachedMemory>> PrepareMemoryFromTokens(
      const torch::Tensor& geometry_tokens, const std::vector<std::string>& prompts) const;

  // v_θ(x, t; prompt_of_row[i]) for every row. REQUIRES x [N, 60] float32, prompt ids valid.
  absl::StatusOr<VelocityOutput> Velocity(const torch::Tensor& x, float t,
                                          const CachedMemory& memory,
                                          const std::vector<int>& prompt_of_row) const;

  // Velocity with each row at its own flow time (cross-request batching in the sampler service).
  absl::StatusOr<VelocityOutput> VelocityPerRowTime(const torch::Tensor& x,
                                                    const std::vector<float>& t_of_row,
                                                    const CachedMemory& memory,
                                                    const std::vector<int>& prompt_of_row) const;

  // Plain Euler integration of the flow ODE from x0 ~ N(0, I) (seeded) over `steps` steps under
  // one prompt. Returns the final normalised states [n, 60]; link_logits (optional) gets the
  // last step's logits.
  absl::StatusOr<torch::Tensor> SampleEuler(const CachedMemory& memory, int prompt, int n,
                                            int steps, uint64_t seed,
                                            torch::Tensor* link_logits = nullptr) const;

  // Tokenises and encodes texts, padded: ids/valid [B, T] -> [B, T, D]. Gradients flow into the
  // builtin text encoder when grad mode is on (training).
  absl::StatusOr<torch::Tensor> EncodeTexts(const std::vector<std::string>& texts,
                                            torch::Tensor* valid) const;

  torch::Tensor Normalize(const torch::Tensor& x) const;    // [.., 60] metres -> normalised
  torch::Tensor Denormalize(const torch::Tensor& x) const;  // inverse

  const ModelConfig& config() const { return config_; }
  const Tokenizer& tokenizer() const { return tokenizer_; }
  const StateStats& stats() const { return stats_; }
  void set_stats(const StateStats& stats);
  int64_t NumParameters() const;         // DiT + text encoder (the trained parts)
  int64_t NumEncoderParameters() const;  // point encoder

  // For the trainer.
  FlowDiTImpl& dit() const { return *dit_; }
  PointEncoder& point_encoder() const { return *point_encoder_; }
  TextEncoder& text_encoder() const { return *text_encoder_; }
  // Trainable parameters of the DiT and (builtin) text encoder.
  std::vector<torch::Tensor> TrainableParameters() const;
  void SetTraining(bool training) const;

 private:
  GraspGenerator() = default;
  ModelConfig config_;
  Tokenizer tokenizer_;
  StateStats stats_;
  torch::Tensor mean_, std_;  // [60]
  std::unique_ptr<PointEncoder> point_encoder_;
  std::unique_ptr<TextEncoder> text_encoder_;
  std::shared_ptr<FlowDiTImpl> dit_;
};

}  // namespace negrasp::model
