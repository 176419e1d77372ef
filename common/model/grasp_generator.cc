#include "common/model/grasp_generator.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <filesystem>
#include <fstream>

#include "absl/strings/str_cat.h"
#include "common/model/modules.h"
#include "common/status/status_macros.h"

namespace negrasp::model {
namespace {

constexpr char kFormat[] = "negrasp-generator-v1";

absl::Status TorchError(const char* what, const c10::Error& e) {
  return absl::InternalError(absl::StrCat(what, ": ", e.what_without_backtrace()));
}

absl::Status CheckPoints(const torch::Tensor& points) {
  if (!points.defined() || points.dim() != 2 || points.size(1) != 3 || points.size(0) == 0) {
    return absl::InvalidArgumentError("points must be a non-empty [P, 3] tensor");
  }
  return absl::OkStatus();
}

// The inputs of both velocity entry points: an [N, 60] state, one prompt id per row (and, for
// VelocityPerRowTime, one flow time per row), every id naming a prompt of `memory`.
absl::Status CheckVelocityInputs(const torch::Tensor& x, const CachedMemory& memory,
                                 const std::vector<int>& prompt_of_row,
                                 const std::vector<float>* t_of_row) {
  if (!x.defined() || x.dim() != 2 || x.size(1) != kStateDim) {
    return absl::InvalidArgumentError("state must be [N, 60]");
  }
  if (t_of_row == nullptr && static_cast<int64_t>(prompt_of_row.size()) != x.size(0)) {
    return absl::InvalidArgumentError(absl::StrCat("prompt_of_row has ", prompt_of_row.size(),
                                                   " entries for ", x.size(0), " rows"));
  }
  if (t_of_row != nullptr && (static_cast<int64_t>(t_of_row->size()) != x.size(0) ||
                              static_cast<int64_t>(prompt_of_row.size()) != x.size(0))) {
    return absl::InvalidArgumentError(absl::StrCat("t_of_row / prompt_of_row have ",
                                                   t_of_row->size(), " / ", prompt_of_row.size(),
                                                   " entries for ", x.size(0), " rows"));
  }
  for (int p : prompt_of_row) {
    if (p < 0 || p >= static_cast<int>(memory.prompts.size())) {
      return absl::InvalidArgumentError(absl::StrCat("prompt id ", p, " out of range"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

GraspGenerator::~GraspGenerator() = default;

absl::StatusOr<std::unique_ptr<GraspGenerator>> GraspGenerator::Create(ModelConfig config,
                                                                       Tokenizer tokenizer,
                                                                       StateStats stats) {
  config.text.vocab_size = tokenizer.vocab_size();
  RETURN_IF_ERROR(config.Validate());
  std::unique_ptr<GraspGenerator> gen(new GraspGenerator());
  gen->config_ = config;
  gen->tokenizer_ = std::move(tokenizer);
  ASSIGN_OR_RETURN(gen->point_encoder_, MakePointEncoder(config.point));
  ASSIGN_OR_RETURN(gen->text_encoder_, MakeTextEncoder(config.text));
  try {
    gen->dit_ = std::make_shared<FlowDiTImpl>(config, gen->text_encoder_->dim(),
                                              gen->point_encoder_->token_dim());
  } catch (const c10::Error& e) {
    return TorchError("building the DiT", e);
  }
  gen->set_stats(stats);
  gen->SetTraining(false);
  return gen;
}

void GraspGenerator::set_stats(const StateStats& stats) {
  stats_ = stats;
  mean_ = torch::from_blob(stats_.mean.data(), {kStateDim}, torch::kFloat).clone();
  std_ = torch::from_blob(stats_.std.data(), {kStateDim}, torch::kFloat).clone();
}

absl::Status GraspGenerator::Save(const std::string& dir, const nlohmann::json& metadata) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return absl::PermissionDeniedError("cannot create " + dir + ": " + ec.message());
  nlohmann::json j{{"format", kFormat},
                   {"model", config_.ToJson()},
                   {"tokenizer", tokenizer_.ToJson()},
                   {"state_stats", stats_.ToJson()},
                   {"num_parameters", NumParameters()},
                   {"num_point_encoder_parameters", NumEncoderParameters()},
                   {"training", metadata}};
  RETURN_IF_ERROR(point_encoder_->Save(dir + "/point_encoder.pt"));
  RETURN_IF_ERROR(text_encoder_->Save(dir + "/text_encoder.pt"));
  try {
    torch::save(std::static_pointer_cast<torch::nn::Module>(dit_), dir + "/dit.pt");
  } catch (const c10::Error& e) {
    return TorchError("saving the DiT", e);
  }
  // config.json last: its presence marks a complete checkpoint.
  const std::string tmp = dir + "/config.json.tmp";
  {
    std::ofstream out(tmp);
    out << j.dump(1) << "\n";
    if (!out) return absl::DataLossError("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, dir + "/config.json", ec);
  if (ec) return absl::DataLossError("cannot rename " + tmp + ": " + ec.message());
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<GraspGenerator>> GraspGenerator::Load(const std::string& dir) {
  std::ifstream in(dir + "/config.json");
  if (!in) return absl::NotFoundError("no checkpoint at " + dir + " (config.json missing)");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    return absl::DataLossError(absl::StrCat(dir, "/config.json: ", e.what()));
  }
  if (j.value("format", "") != kFormat) {
    return absl::FailedPreconditionError(
        absl::StrCat(dir, "/config.json: format is not ", kFormat));
  }
  ASSIGN_OR_RETURN(ModelConfig config, ModelConfig::FromJson(j.at("model")));
  ASSIGN_OR_RETURN(Tokenizer tokenizer, Tokenizer::FromJson(j.at("tokenizer")));
  ASSIGN_OR_RETURN(StateStats stats, StateStats::FromJson(j.at("state_stats")));
  if (config.text.vocab_size != tokenizer.vocab_size()) {
    return absl::DataLossError("tokenizer size does not match the model's vocab_size");
  }
  ASSIGN_OR_RETURN(auto gen, Create(config, std::move(tokenizer), stats));
  RETURN_IF_ERROR(gen->point_encoder_->Load(dir + "/point_encoder.pt"));
  RETURN_IF_ERROR(gen->text_encoder_->Load(dir + "/text_encoder.pt"));
  try {
    auto module = std::static_pointer_cast<torch::nn::Module>(gen->dit_);
    torch::load(module, dir + "/dit.pt");
  } catch (const c10::Error& e) {
    return TorchError(("loading " + dir + "/dit.pt").c_str(), e);
  }
  gen->SetTraining(false);
  return gen;
}

absl::StatusOr<torch::Tensor> GraspGenerator::GeometryTokens(const torch::Tensor& points) const {
  RETURN_IF_ERROR(CheckPoints(points));
  try {
    auto idx = ResampleIndices(points.size(0), config_.point.num_points);
    auto sampled = points.to(torch::kFloat).index_select(0, torch::tensor(idx, torch::kLong));
    ASSIGN_OR_RETURN(PointEncoding enc, point_encoder_->Encode(sampled.unsqueeze(0)));
    return torch::cat({enc.tokens[0], enc.centers[0]}, 1).contiguous();
  } catch (const c10::Error& e) {
    return TorchError("geometry tokens", e);
  }
}

absl::StatusOr<torch::Tensor> GraspGenerator::PointFeatures(const torch::Tensor& points) const {
  RETURN_IF_ERROR(CheckPoints(points));
  ASSIGN_OR_RETURN(PointEncoding enc, point_encoder_->Encode(points.unsqueeze(0)));
  if (!enc.point_features.defined()) {
    return absl::UnimplementedError("this point encoder provides no per-point features");
  }
  return enc.point_features[0];
}

absl::StatusOr<torch::Tensor> GraspGenerator::EncodeTexts(const std::vector<std::string>& texts,
                                                          torch::Tensor* valid) const {
  try {
    std::vector<std::vector<int>> ids;
    int64_t longest = 1;
    for (const auto& t : texts) {
      ids.push_back(tokenizer_.Encode(t, config_.text.max_tokens));
      longest = std::max<int64_t>(longest, ids.back().size());
    }
    const int64_t b = static_cast<int64_t>(texts.size());
    auto id_t = torch::full({b, longest}, Tokenizer::kPad, torch::kLong);
    auto valid_t = torch::zeros({b, longest}, torch::kBool);
    auto ia = id_t.accessor<int64_t, 2>();
    auto va = valid_t.accessor<bool, 2>();
    for (int64_t i = 0; i < b; ++i) {
      for (size_t k = 0; k < ids[i].size(); ++k) {
        ia[i][k] = ids[i][k];
        va[i][k] = true;
      }
    }
    if (valid) *valid = valid_t;
    return text_encoder_->Encode(id_t, valid_t);
  } catch (const c10::Error& e) {
    return TorchError("encoding texts", e);
  }
}

absl::StatusOr<std::shared_ptr<const CachedMemory>> GraspGenerator::PrepareMemory(
    const torch::Tensor& points, const std::vector<std::string>& prompts) const {
  ASSIGN_OR_RETURN(torch::Tensor tokens, GeometryTokens(points));
  return PrepareMemoryFromTokens(tokens, prompts);
}

absl::StatusOr<std::shared_ptr<const CachedMemory>> GraspGenerator::PrepareMemoryFromTokens(
    const torch::Tensor& geometry_tokens, const std::vector<std::string>& prompts) const {
  if (prompts.empty()) return absl::InvalidArgumentError("PrepareMemory needs >= 1 prompt");
  if (geometry_tokens.dim() != 2 || geometry_tokens.size(1) != point_encoder_->token_dim() + 3) {
    return absl::InvalidArgumentError("geometry rows must be [M, token_dim + 3]");
  }
  try {
    torch::NoGradGuard no_grad;
    std::vector<torch::Tensor> texts;
    for (const auto& p : prompts) {
      if (p.empty()) {
        texts.emplace_back();  // null token
        continue;
      }
      ASSIGN_OR_RETURN(torch::Tensor enc, EncodeTexts({p}, nullptr));
      texts.push_back(enc[0]);
    }
    return std::make_shared<const CachedMemory>(dit_->PrepareMemory(geometry_tokens, texts));
  } catch (const c10::Error& e) {
    return TorchError("preparing memory", e);
  }
}

absl::StatusOr<VelocityOutput> GraspGenerator::Velocity(
    const torch::Tensor& x, float t, const CachedMemory& memory,
    const std::vector<int>& prompt_of_row) const {
  RETURN_IF_ERROR(CheckVelocityInputs(x, memory, prompt_of_row, /*t_of_row=*/nullptr));
  try {
    torch::NoGradGuard no_grad;
    DiTOutput out = dit_->Velocity(x.to(torch::kFloat).contiguous(), t, memory, prompt_of_row);
    return VelocityOutput{out.velocity, out.link_logits};
  } catch (const c10::Error& e) {
    return TorchError("velocity", e);
  }
}

absl::StatusOr<VelocityOutput> GraspGenerator::VelocityPerRowTime(
    const torch::Tensor& x, const std::vector<float>& t_of_row, const CachedMemory& memory,
    const std::vector<int>& prompt_of_row) const {
  RETURN_IF_ERROR(CheckVelocityInputs(x, memory, prompt_of_row, &t_of_row));
  try {
    torch::NoGradGuard no_grad;
    DiTOutput out =
        dit_->VelocityPerRowTime(x.to(torch::kFloat).contiguous(), t_of_row, memory, prompt_of_row);
    return VelocityOutput{out.velocity, out.link_logits};
  } catch (const c10::Error& e) {
    return TorchError("velocity", e);
  }
}

absl::StatusOr<torch::Tensor> GraspGenerator::SampleEuler(const CachedMemory& memory, int prompt,
                                                          int n, int steps, uint64_t seed,
                                                          torch::Tensor* link_logits) const {
  if (n <= 0 || steps <= 0) return absl::InvalidArgumentError("n and steps must be > 0");
  auto gen = at::make_generator<at::CPUGeneratorImpl>(seed);
  auto x = torch::randn({n, kStateDim}, gen, torch::kFloat);
  const float dt = 1.f / steps;
  std::vector<int> rows(n, prompt);
  for (int i = 0; i < steps; ++i) {
    ASSIGN_OR_RETURN(VelocityOutput v, Velocity(x, i * dt, memory, rows));
    x = x + v.velocity * dt;
    if (link_logits && i == steps - 1) *link_logits = v.link_logits;
  }
  return x;
}

torch::Tensor GraspGenerator::Normalize(const torch::Tensor& x) const { return (x - mean_) / std_; }
torch::Tensor GraspGenerator::Denormalize(const torch::Tensor& x) const { return x * std_ + mean_; }

std::vector<torch::Tensor> GraspGenerator::TrainableParameters() const {
  auto params = dit_->parameters();
  if (auto* text = text_encoder_->builtin()) {
    for (auto& p : text->parameters()) params.push_back(p);
  }
  return params;
}

void GraspGenerator::SetTraining(bool training) const {
  dit_->train(training);
  if (auto* text = text_encoder_->builtin()) text->train(training);
  if (auto* point = point_encoder_->builtin()) point->train(false);  // frozen after pretraining
}

int64_t GraspGenerator::NumParameters() const {
  int64_t n = 0;
  for (const auto& p : TrainableParameters()) n += p.numel();
  return n;
}

int64_t GraspGenerator::NumEncoderParameters() const {
  int64_t n = 0;
  if (auto* point = point_encoder_->builtin()) {
    for (const auto& p : point->parameters()) n += p.numel();
  }
  return n;
}

}  // namespace negrasp::model
