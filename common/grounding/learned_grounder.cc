#include "common/grounding/learned_grounder.h"

#include <torch/script.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "absl/strings/str_cat.h"
#include "common/geometry/point_kdtree.h"
#include "common/grounding/names.h"
#include "common/model/cpu_runtime.h"
#include "common/model/encoders.h"
#include "common/model/model_config.h"
#include "common/model/modules.h"
#include "common/status/status_macros.h"
#include "common/text/text.h"

namespace negrasp::grounding {
namespace {

absl::Status TorchError(const std::string& what, const c10::Error& e) {
  return absl::InternalError(absl::StrCat(what, ": ", e.what_without_backtrace()));
}

absl::StatusOr<nlohmann::json> ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  try {
    nlohmann::json j;
    in >> j;
    return j;
  } catch (const nlohmann::json::exception& e) {
    return absl::DataLossError(absl::StrCat(path, ": ", e.what()));
  }
}

torch::Tensor PointsTensor(const std::vector<Eigen::Vector3f>& points) {
  auto t = torch::empty({static_cast<int64_t>(points.size()), 3}, torch::kFloat);
  float* p = t.data_ptr<float>();
  for (size_t i = 0; i < points.size(); ++i) {
    p[3 * i] = points[i].x();
    p[3 * i + 1] = points[i].y();
    p[3 * i + 2] = points[i].z();
  }
  return t;
}

// Arg-max labels and softmax confidences of logits [P, K] into `result`.
void LabelsFromScores(const torch::Tensor& scores, GroundingResult* result) {
  auto probs = torch::softmax(scores.to(torch::kFloat), 1);
  auto best = probs.max(1);
  auto conf = std::get<0>(best).contiguous();
  auto idx = std::get<1>(best).to(torch::kInt).contiguous();
  const int64_t p = scores.size(0);
  result->labels.assign(idx.data_ptr<int32_t>(), idx.data_ptr<int32_t>() + p);
  result->confidence.assign(conf.data_ptr<float>(), conf.data_ptr<float>() + p);
}

// Both backends' Ground: `scores_fn(category)` does the backend's torch work, without autograd,
// and returns logits [P, K]; they become labels, confidences and the forbidden region. A torch
// error becomes INTERNAL, prefixed by the backend's name.
template <typename ScoresFn>
absl::StatusOr<GroundingResult> GroundWithScores(const std::string& backend,
                                                 const GroundingInput& input, ScoresFn scores_fn) {
  try {
    torch::NoGradGuard no_grad;
    const std::string category = ResolveCategory(input.category, input.vocabulary);
    ASSIGN_OR_RETURN(torch::Tensor scores, scores_fn(category));
    GroundingResult result;
    result.backend = backend;
    LabelsFromScores(scores, &result);
    FillForbiddenRegion(input, &result);
    return result;
  } catch (const c10::Error& e) {
    return TorchError(absl::StrCat(backend, " grounding"), e);
  }
}

class LearnedGrounder final : public Grounder {
 public:
  LearnedGrounder(std::shared_ptr<const PointFeatureExtractor> extractor, GroundingHead head)
      : extractor_(std::move(extractor)), head_(std::move(head)) {
    head_->eval();
  }
  std::string name() const override { return "learned"; }

  absl::StatusOr<GroundingResult> Ground(const GroundingInput& input) const override {
    model::UseConfiguredThreads();  // called from gRPC's threads (common/model/cpu_runtime.h)
    ASSIGN_OR_RETURN(torch::Tensor features, extractor_->Features(input.points));
    return GroundWithScores(name(), input,
                            [&](const std::string& category) -> absl::StatusOr<torch::Tensor> {
                              auto head = head_.ptr();
                              return head->Scores(head->EmbedCloud(features),
                                                  head->EmbedNames(input.vocabulary, category));
                            });
  }

 private:
  std::shared_ptr<const PointFeatureExtractor> extractor_;
  GroundingHead head_;
};

class TorchScriptGrounder final : public Grounder {
 public:
  TorchScriptGrounder(torch::jit::Module module, GroundingHead head)
      : module_(std::move(module)), head_(std::move(head)) {
    module_.eval();
    head_->eval();
  }
  std::string name() const override { return "torchscript"; }

  absl::StatusOr<GroundingResult> Ground(const GroundingInput& input) const override {
    model::UseConfiguredThreads();
    return GroundWithScores(
        name(), input, [&](const std::string& category) -> absl::StatusOr<torch::Tensor> {
          auto names = head_.ptr()->EmbedNames(input.vocabulary, category);
          auto points = PointsTensor(input.points);
          auto out = module_.forward({points, names});
          if (!out.isTensor()) {
            return absl::InternalError("torchscript grounding: forward() did not return a tensor");
          }
          auto scores = out.toTensor();
          const int64_t p = points.size(0), k = names.size(0);
          if (scores.dim() != 2 || scores.size(0) != p || scores.size(1) != k) {
            return absl::InternalError(absl::StrCat("torchscript grounding: module returned shape ",
                                                    c10::str(scores.sizes()), ", expected [", p,
                                                    ", ", k, "]"));
          }
          if (!torch::isfinite(scores).all().item<bool>()) {
            return absl::InternalError("torchscript grounding: module returned non-finite scores");
          }
          return scores;
        });
  }

 private:
  // forward() is not const on jit::Module, though inference leaves the module unchanged.
  mutable torch::jit::Module module_;
  GroundingHead head_;
};

}  // namespace

int HeadConfig::input_dim() const {
  return context == kHeadContextGlobal ? 3 * feature_dim : feature_dim;
}

nlohmann::json HeadConfig::ToJson() const {
  return {{"feature_dim", feature_dim},
          {"hidden", hidden},
          {"embed_dim", embed_dim},
          {"num_buckets", num_buckets},
          {"context", context}};
}

absl::StatusOr<HeadConfig> HeadConfig::FromJson(const nlohmann::json& j) {
  HeadConfig c;
  try {
    c.feature_dim = j.at("feature_dim").get<int>();
    c.hidden = j.at("hidden").get<int>();
    c.embed_dim = j.at("embed_dim").get<int>();
    c.num_buckets = j.at("num_buckets").get<int>();
    c.context = j.value("context", std::string(kHeadContextNone));  // absent before issue 22
  } catch (const nlohmann::json::exception& e) {
    return absl::DataLossError(absl::StrCat("grounding head config: ", e.what()));
  }
  if (c.feature_dim <= 0 || c.hidden <= 0 || c.embed_dim <= 0 || c.num_buckets <= 0) {
    return absl::DataLossError("grounding head config: sizes must be positive");
  }
  if (c.context != kHeadContextNone && c.context != kHeadContextGlobal) {
    return absl::DataLossError(
        absl::StrCat("grounding head config: unknown context '", c.context, "'"));
  }
  return c;
}

GroundingHeadImpl::GroundingHeadImpl(const HeadConfig& config) : config_(config) {
  point_mlp_ = register_module(
      "point_mlp",
      torch::nn::Sequential(torch::nn::LayerNorm(torch::nn::LayerNormOptions({config.input_dim()})),
                            torch::nn::Linear(config.input_dim(), config.hidden), torch::nn::GELU(),
                            torch::nn::Linear(config.hidden, config.embed_dim)));
  name_bag_ = register_module(
      "name_bag",
      torch::nn::EmbeddingBag(
          torch::nn::EmbeddingBagOptions(config.num_buckets, config.embed_dim).mode(torch::kSum)));
  // Initial temperature 10 (CLIP-style logit scale on cosines); learned in log space.
  log_scale_ = register_parameter("log_scale", torch::full({1}, std::log(10.f)));
  torch::NoGradGuard no_grad;
  // Small initial name embeddings: a feature never seen in training adds almost nothing.
  name_bag_->weight.normal_(0, 0.01);
}

torch::Tensor GroundingHeadImpl::CloudContext(const torch::Tensor& cloud_features) {
  auto f = cloud_features.to(torch::kFloat);
  return torch::cat({f.mean(0, /*keepdim=*/true), std::get<0>(f.max(0, /*keepdim=*/true))}, 1);
}

torch::Tensor GroundingHeadImpl::EmbedPoints(const torch::Tensor& features,
                                             const torch::Tensor& context) {
  torch::Tensor input = features.to(torch::kFloat);
  if (config_.context == kHeadContextGlobal) {
    TORCH_CHECK(context.defined(), "the grounding head's global context is missing");
    input = torch::cat({input, context.to(torch::kFloat).expand({input.size(0), -1})}, 1);
  }
  return torch::nn::functional::normalize(
      point_mlp_->forward(input), torch::nn::functional::NormalizeFuncOptions().dim(1).eps(1e-6));
}

torch::Tensor GroundingHeadImpl::EmbedCloud(const torch::Tensor& cloud_features) {
  return EmbedPoints(cloud_features, config_.context == kHeadContextGlobal
                                         ? CloudContext(cloud_features)
                                         : torch::Tensor());
}

torch::Tensor GroundingHeadImpl::EmbedNames(const std::vector<std::string>& names,
                                            const std::string& category,
                                            const std::function<bool(int, FeatureKind)>& keep) {
  std::vector<int64_t> flat, offsets;
  for (size_t n = 0; n < names.size(); ++n) {
    offsets.push_back(static_cast<int64_t>(flat.size()));
    for (const NameFeature& f : NameFeatures(names[n], category, config_.num_buckets)) {
      if (!keep || keep(static_cast<int>(n), f.kind)) flat.push_back(f.bucket);
    }
  }
  if (flat.empty()) {
    return torch::zeros({static_cast<int64_t>(names.size()), config_.embed_dim});
  }
  auto input = torch::tensor(flat, torch::kLong);
  auto off = torch::tensor(offsets, torch::kLong);
  auto bag = name_bag_->forward(input, off);
  return torch::nn::functional::normalize(
      bag, torch::nn::functional::NormalizeFuncOptions().dim(1).eps(1e-6));
}

torch::Tensor GroundingHeadImpl::Scores(const torch::Tensor& point_embeddings,
                                        const torch::Tensor& name_embeddings) {
  // Clamped like CLIP's logit scale so the softmax cannot collapse during training.
  auto scale = log_scale_.clamp(0.f, std::log(100.f)).exp();
  return torch::matmul(point_embeddings, name_embeddings.t()) * scale;
}

float GroundingHeadImpl::scale() const {
  return std::exp(std::min(std::max(log_scale_.item<float>(), 0.f), std::log(100.f)));
}

absl::StatusOr<std::string> FileFingerprint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  uint64_t h = text::kFnv1aSeed;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof(buf));
    h = text::Fnv1aBytes(buf, static_cast<size_t>(in.gcount()), h);
  }
  return text::HashHex(h);
}

absl::StatusOr<std::unique_ptr<PointFeatureExtractor>> PointFeatureExtractor::Load(
    const std::string& model_dir, const std::string& weights_path) {
  ASSIGN_OR_RETURN(nlohmann::json j, ReadJson(model_dir + "/config.json"));
  if (!j.contains("model")) {
    return absl::DataLossError(absl::StrCat(model_dir, "/config.json: no \"model\" section"));
  }
  ASSIGN_OR_RETURN(model::ModelConfig config, model::ModelConfig::FromJson(j.at("model")));
  ASSIGN_OR_RETURN(auto encoder, model::MakePointEncoder(config.point));
  const std::string weights = weights_path.empty() ? model_dir + "/point_encoder.pt" : weights_path;
  std::unique_ptr<PointFeatureExtractor> out(new PointFeatureExtractor());
  RETURN_IF_ERROR(encoder->Load(weights));
  out->encoder_ = std::move(encoder);
  out->num_points_ = config.point.num_points;
  out->feature_dim_ = config.point.point_feature_dim;
  if (out->encoder_->builtin() != nullptr) {
    out->UpdateFingerprint();
  } else {
    ASSIGN_OR_RETURN(out->fingerprint_, FileFingerprint(weights));
  }
  return out;
}

PointFeatureExtractor::~PointFeatureExtractor() = default;

model::PatchPointEncoderImpl* PointFeatureExtractor::trainable_encoder() {
  return encoder_->builtin();
}

void PointFeatureExtractor::UpdateFingerprint() {
  model::PatchPointEncoderImpl* builtin = encoder_->builtin();
  if (builtin == nullptr) return;  // a TorchScript encoder's fingerprint is its file's
  // Of the weights, not the file: every checkpoint of a training run rewrites the frozen
  // encoder, and the head must keep matching it.
  uint64_t h = text::kFnv1aSeed;
  for (const auto& item : builtin->named_parameters(/*recurse=*/true)) {
    h = text::Fnv1a(item.key(), h);
    torch::Tensor t = item.value().detach().to(torch::kFloat).contiguous();
    h = text::Fnv1aBytes(t.data_ptr<float>(), t.numel() * sizeof(float), h);
  }
  fingerprint_ = text::HashHex(h);
}

absl::Status PointFeatureExtractor::SaveWeights(const std::string& path) const {
  if (encoder_->builtin() == nullptr) {
    return absl::FailedPreconditionError("a TorchScript point encoder is never fine-tuned");
  }
  return encoder_->Save(path);
}

absl::StatusOr<torch::Tensor> PointFeatureExtractor::Features(
    const std::vector<Eigen::Vector3f>& points) const {
  if (points.empty()) return absl::InvalidArgumentError("points: the cloud is empty");
  try {
    const int64_t p = static_cast<int64_t>(points.size());
    const std::vector<int64_t> idx = model::ResampleIndices(p, num_points_);
    auto all = PointsTensor(points);
    auto sampled = all.index_select(0, torch::tensor(idx, torch::kLong));
    ASSIGN_OR_RETURN(model::PointEncoding enc, encoder_->Encode(sampled.unsqueeze(0)));
    if (!enc.point_features.defined()) {
      return absl::FailedPreconditionError("the point encoder provides no per-point features");
    }
    auto sampled_features = enc.point_features[0].to(torch::kFloat).contiguous();
    if (sampled_features.size(1) != feature_dim_) {
      return absl::InternalError(absl::StrCat("point encoder returned ", sampled_features.size(1),
                                              " features per point, expected ", feature_dim_));
    }
    // Every point takes its nearest resampled point's feature (exact for the sampled ones).
    std::vector<Eigen::Vector3f> centres;
    centres.reserve(idx.size());
    for (int64_t i : idx) centres.push_back(points[i]);
    const geometry::PointKdTree tree(std::move(centres));
    std::vector<int64_t> nearest(p);
    for (int64_t i = 0; i < p; ++i) {
      float d = 0;
      nearest[i] = tree.Nearest(points[i], &d);
    }
    return sampled_features.index_select(0, torch::tensor(nearest, torch::kLong));
  } catch (const c10::Error& e) {
    return TorchError("point features", e);
  }
}

absl::Status SaveHead(GroundingHead& head, const std::string& encoder_fingerprint,
                      const nlohmann::json& metadata, const std::string& dir,
                      const PointFeatureExtractor* own_encoder) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return absl::InternalError(absl::StrCat("cannot create ", dir, ": ", ec.message()));
  try {
    torch::save(head, dir + "/head.pt");
  } catch (const c10::Error& e) {
    return TorchError("saving " + dir + "/head.pt", e);
  }
  nlohmann::json j = {{"format", kHeadFormat},
                      {"head", head->config().ToJson()},
                      {"encoder_fingerprint", encoder_fingerprint},
                      {"scale", head->scale()},
                      {"training", metadata}};
  if (own_encoder != nullptr) {
    RETURN_IF_ERROR(own_encoder->SaveWeights(dir + "/" + kOwnEncoderFile));
    j["own_encoder"] = {{"file", kOwnEncoderFile}, {"fingerprint", own_encoder->fingerprint()}};
  }
  std::ofstream out(dir + "/config.json");
  out << j.dump(1) << "\n";
  if (!out) return absl::InternalError(absl::StrCat("cannot write ", dir, "/config.json"));
  return absl::OkStatus();
}

absl::StatusOr<GroundingHead> LoadHead(const std::string& dir, std::string* encoder_fingerprint,
                                       nlohmann::json* metadata) {
  ASSIGN_OR_RETURN(nlohmann::json j, ReadJson(dir + "/config.json"));
  if (j.value("format", "") != kHeadFormat) {
    return absl::FailedPreconditionError(
        absl::StrCat(dir, "/config.json: format is not ", kHeadFormat));
  }
  if (!j.contains("head")) return absl::DataLossError(dir + "/config.json: no \"head\"");
  ASSIGN_OR_RETURN(HeadConfig config, HeadConfig::FromJson(j.at("head")));
  if (encoder_fingerprint) *encoder_fingerprint = j.value("encoder_fingerprint", "");
  if (metadata) *metadata = j.value("training", nlohmann::json::object());
  GroundingHead head(config);
  try {
    torch::load(head, dir + "/head.pt");
  } catch (const c10::Error& e) {
    return TorchError("loading " + dir + "/head.pt", e);
  }
  head->eval();
  return head;
}

std::unique_ptr<Grounder> MakeLearnedGrounder(
    std::shared_ptr<const PointFeatureExtractor> extractor, GroundingHead head) {
  return std::make_unique<LearnedGrounder>(std::move(extractor), std::move(head));
}

absl::StatusOr<std::unique_ptr<Grounder>> LoadLearnedGrounder(const std::string& model_dir,
                                                              std::string head_dir) {
  if (head_dir.empty()) head_dir = model_dir + "/grounding";
  std::string fingerprint;
  ASSIGN_OR_RETURN(GroundingHead head, LoadHead(head_dir, &fingerprint));
  ASSIGN_OR_RETURN(nlohmann::json j, ReadJson(head_dir + "/config.json"));
  std::string encoder_path = model_dir + "/point_encoder.pt";
  if (j.contains("own_encoder")) {
    // The head's own fine-tuned encoder: the generator's weights do not matter to it.
    const nlohmann::json& own = j.at("own_encoder");
    encoder_path = head_dir + "/" + own.value("file", std::string(kOwnEncoderFile));
    fingerprint = own.value("fingerprint", "");
  }
  ASSIGN_OR_RETURN(auto extractor, PointFeatureExtractor::Load(model_dir, encoder_path));
  if (fingerprint != extractor->fingerprint()) {
    return absl::FailedPreconditionError(
        absl::StrCat(head_dir, " was trained on point encoder ", fingerprint, " but ", encoder_path,
                     " is ", extractor->fingerprint(), "; retrain with negrasp-train-grounding"));
  }
  if (head->config().feature_dim != extractor->feature_dim()) {
    return absl::FailedPreconditionError(
        absl::StrCat(head_dir, ": head expects ", head->config().feature_dim,
                     " features per point, the encoder gives ", extractor->feature_dim()));
  }
  return MakeLearnedGrounder(std::shared_ptr<const PointFeatureExtractor>(std::move(extractor)),
                             std::move(head));
}

absl::StatusOr<std::unique_ptr<Grounder>> LoadTorchScriptGrounder(const std::string& module_path,
                                                                  GroundingHead head) {
  if (!std::filesystem::exists(module_path)) {
    return absl::NotFoundError(absl::StrCat("torchscript module ", module_path, " not found"));
  }
  try {
    torch::jit::Module module = torch::jit::load(module_path);
    return std::unique_ptr<Grounder>(new TorchScriptGrounder(std::move(module), std::move(head)));
  } catch (const c10::Error& e) {
    return absl::InvalidArgumentError(absl::StrCat(
        "torchscript module ", module_path, " cannot be loaded: ", e.what_without_backtrace()));
  }
}

}  // namespace negrasp::grounding
