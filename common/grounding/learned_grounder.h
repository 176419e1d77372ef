#pragma once
// The learned grounding backend (paper Sec. 3.2, Find3D's role) and the TorchScript plug-in.
//
// Scoring, as Find3D does it: every point's feature from a part-aware point encoder
// (common/model, PartField's role, pretrained on part segmentation: the generator checkpoint's
// own, frozen, or the head's fine-tuned copy of it, see "Weights") is projected to a unit
// embedding; every candidate name of the call gets a unit embedding from a small name encoder
// (a sum of hashed word, word-pair, character-trigram and category-crossed word embeddings,
// names.h); the score is the cosine similarity times a learned temperature, the label is the
// arg-max over the call's candidates and the confidence its softmax probability.
//
//   ASSIGN_OR_RETURN(auto g, LoadLearnedGrounder("models/small"));   // + models/small/grounding
//   ASSIGN_OR_RETURN(GroundingResult r, g->Ground(input));
//
// Point features: the encoder sees the cloud resampled to its configured num_points (the same
// ResampleIndices as its pretraining); every other point takes the feature of its nearest
// resampled point, so clouds of any density get the features the encoder was trained on.
//
// Context (HeadConfig::context "global"): each point's feature is concatenated with the cloud's
// descriptor, the mean and the max of every point's feature, so the head sees which shape the
// point belongs to (a part's size relative to the rest) and not only its neighbourhood.
//
// Weights: DIR/grounding/config.json (format "negrasp-grounding-v1", head sizes, the encoder's
// fingerprint, training metadata) and DIR/grounding/head.pt. A head trained on another encoder
// (fingerprint mismatch) is refused with FAILED_PRECONDITION: retrain it with
// negrasp-train-grounding after replacing the checkpoint. A head trained with its own fine-tuned
// copy of the encoder (negrasp-train-grounding --finetune_encoder) stores it as
// DIR/grounding/point_encoder.pt, named in config.json's "own_encoder" with its fingerprint and
// the fingerprint of the generator encoder it started from; the generator's point_encoder.pt is
// then never read for its weights (only the architecture in DIR/config.json), so it stays the
// generator's. Configs without "context" or "own_encoder" (heads before issue 22) load as before.
//
// Thread safety: const methods may run concurrently after loading (inference only).

// torch/torch.h (not torch/types.h): the head is a torch::nn::Module. Only the torch TUs of
// grounding (backends, training, their tests and tools) include this header.
#include <torch/torch.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/grounding/grounder.h"
#include "common/grounding/names.h"
#include "nlohmann/json.hpp"

namespace negrasp::model {
class PointEncoder;
class PatchPointEncoderImpl;
}  // namespace negrasp::model

namespace negrasp::grounding {

inline constexpr char kHeadFormat[] = "negrasp-grounding-v1";
// HeadConfig::context values.
inline constexpr char kHeadContextNone[] = "none";
inline constexpr char kHeadContextGlobal[] = "global";

struct HeadConfig {
  int feature_dim = 64;    // the encoder's point_feature_dim
  int hidden = 128;        // point projection MLP width
  int embed_dim = 64;      // E: the joint point/name embedding width
  int num_buckets = 8192;  // hashed name-feature buckets
  // "none": the point's feature alone; "global": also the cloud's descriptor (CloudContext).
  std::string context = kHeadContextNone;
  // Width of the point MLP's input: feature_dim, or 3 x feature_dim with the global context.
  int input_dim() const;
  nlohmann::json ToJson() const;
  static absl::StatusOr<HeadConfig> FromJson(const nlohmann::json& j);
};

// The trainable part: point projection, name embedding bag and temperature.
class GroundingHeadImpl : public torch::nn::Module {
 public:
  explicit GroundingHeadImpl(const HeadConfig& config);
  // The cloud's descriptor for the "global" context: [1, 2F] = (mean, max) over the cloud's
  // point features [P, F].
  static torch::Tensor CloudContext(const torch::Tensor& cloud_features);
  // features [P, F] -> unit embeddings [P, E]. With the "global" context, `context` is
  // CloudContext of the cloud ([1, 2F], or one row per point [P, 2F]); it is ignored otherwise.
  torch::Tensor EmbedPoints(const torch::Tensor& features,
                            const torch::Tensor& context = torch::Tensor());
  // EmbedPoints of a whole cloud: the context is the cloud's own.
  torch::Tensor EmbedCloud(const torch::Tensor& cloud_features);
  // One unit embedding per name, [K, E] (names of the call, `category` an ontology name or "").
  // `keep` (training only) filters each name's features (feature dropout); nullptr keeps all.
  torch::Tensor EmbedNames(const std::vector<std::string>& names, const std::string& category,
                           const std::function<bool(int name, FeatureKind kind)>& keep = nullptr);
  // exp(log_scale) * cos: [P, E] x [K, E] -> [P, K] logits.
  torch::Tensor Scores(const torch::Tensor& point_embeddings, const torch::Tensor& name_embeddings);
  const HeadConfig& config() const { return config_; }
  float scale() const;

 private:
  HeadConfig config_;
  torch::nn::Sequential point_mlp_{nullptr};
  torch::nn::EmbeddingBag name_bag_{nullptr};
  torch::Tensor log_scale_;
};
TORCH_MODULE(GroundingHead);

// Per-point features of the frozen point encoder of a generator checkpoint directory (reads
// config.json's "model" and point_encoder.pt, or `weights` instead of the latter; the DiT is not
// loaded).
class PointFeatureExtractor {
 public:
  static absl::StatusOr<std::unique_ptr<PointFeatureExtractor>> Load(
      const std::string& model_dir, const std::string& weights = "");
  ~PointFeatureExtractor();
  // points (m) -> [P, feature_dim] float32.
  absl::StatusOr<torch::Tensor> Features(const std::vector<Eigen::Vector3f>& points) const;
  int feature_dim() const { return feature_dim_; }
  // Points the encoder sees (the cloud is resampled to them, model::ResampleIndices).
  int num_points() const { return num_points_; }
  // FNV-1a 64 of the encoder's parameters (of point_encoder.pt for a TorchScript encoder), hex:
  // ties a trained head to its encoder.
  const std::string& fingerprint() const { return fingerprint_; }
  // The builtin encoder, for fine-tuning (training.h); nullptr for a TorchScript encoder. Call
  // UpdateFingerprint() after changing its weights.
  model::PatchPointEncoderImpl* trainable_encoder();
  void UpdateFingerprint();
  // Writes the encoder's weights (builtin only; FailedPrecondition for TorchScript).
  absl::Status SaveWeights(const std::string& path) const;

 private:
  PointFeatureExtractor() = default;
  std::unique_ptr<model::PointEncoder> encoder_;
  int num_points_ = 0;
  int feature_dim_ = 0;
  std::string fingerprint_;
};

// FNV-1a 64 of a file's bytes, as 16 hex digits; NOT_FOUND when unreadable.
absl::StatusOr<std::string> FileFingerprint(const std::string& path);

// Saves/loads a head: DIR/config.json + DIR/head.pt. `metadata` goes under "training".
// `own_encoder` (optional): the head's fine-tuned encoder, written to DIR/point_encoder.pt;
// `encoder_fingerprint` is then the generator encoder it was initialised from.
absl::Status SaveHead(GroundingHead& head, const std::string& encoder_fingerprint,
                      const nlohmann::json& metadata, const std::string& dir,
                      const PointFeatureExtractor* own_encoder = nullptr);
absl::StatusOr<GroundingHead> LoadHead(const std::string& dir, std::string* encoder_fingerprint,
                                       nlohmann::json* metadata = nullptr);
// File name of a head's own encoder inside its directory.
inline constexpr char kOwnEncoderFile[] = "point_encoder.pt";

// The learned backend over a loaded extractor and head.
std::unique_ptr<Grounder> MakeLearnedGrounder(
    std::shared_ptr<const PointFeatureExtractor> extractor, GroundingHead head);
// Loads model_dir's encoder and head_dir's head (default model_dir/grounding) and checks that
// the head was trained on this encoder; a head with its own encoder gets that one (model_dir's
// architecture, head_dir's weights, checked against the fingerprint the head recorded).
absl::StatusOr<std::unique_ptr<Grounder>> LoadLearnedGrounder(const std::string& model_dir,
                                                              std::string head_dir = "");

// The TorchScript backend: `module_path` holds a scripted module whose
// forward(points [P, 3] float32 m, names [K, E] float32) returns scores [P, K]; the names are
// embedded by `head`'s name encoder (E = head's embed_dim). Labels are the arg-max, confidence
// the softmax of the scores. INVALID_ARGUMENT / NOT_FOUND when the module cannot be loaded;
// Ground() answers INTERNAL when the module fails or returns another shape.
absl::StatusOr<std::unique_ptr<Grounder>> LoadTorchScriptGrounder(const std::string& module_path,
                                                                  GroundingHead head);

}  // namespace negrasp::grounding
