#include "common/model/encoders.h"

#include <torch/script.h>
#include <torch/torch.h>

#include "absl/strings/str_cat.h"
#include "common/model/modules.h"

namespace negrasp::model {
namespace {

absl::Status TorchError(const char* what, const c10::Error& e) {
  return absl::InternalError(absl::StrCat(what, ": ", e.what_without_backtrace()));
}

class BuiltinPointEncoder : public PointEncoder {
 public:
  explicit BuiltinPointEncoder(const PointEncoderConfig& config) : module_(config) {}
  absl::StatusOr<PointEncoding> Encode(const torch::Tensor& points) override {
    try {
      torch::NoGradGuard no_grad;
      auto out = module_->forward(points.to(torch::kFloat));
      return PointEncoding{out.tokens, out.point_features, out.centers};
    } catch (const c10::Error& e) {
      return TorchError("point encoder", e);
    }
  }
  int token_dim() const override { return module_->config().width; }
  PatchPointEncoderImpl* builtin() override { return module_.get(); }
  absl::Status Save(const std::string& path) const override {
    try {
      torch::save(module_, path);
      return absl::OkStatus();
    } catch (const c10::Error& e) {
      return TorchError("saving point encoder", e);
    }
  }
  absl::Status Load(const std::string& path) override {
    try {
      torch::load(module_, path);
      return absl::OkStatus();
    } catch (const c10::Error& e) {
      return TorchError(("loading point encoder " + path).c_str(), e);
    }
  }

 private:
  PatchPointEncoder module_;
};

class ScriptedPointEncoder : public PointEncoder {
 public:
  ScriptedPointEncoder(torch::jit::Module module, int width)
      : module_(std::move(module)), width_(width) {
    module_.eval();
  }
  absl::StatusOr<PointEncoding> Encode(const torch::Tensor& points) override {
    try {
      torch::NoGradGuard no_grad;
      auto out = module_.forward({points.to(torch::kFloat)});
      PointEncoding enc;
      if (out.isTuple()) {
        auto elems = out.toTuple()->elements();
        if (elems.empty())
          return absl::InvalidArgumentError("TorchScript point encoder: empty tuple");
        enc.tokens = elems[0].toTensor();
        if (elems.size() > 1) enc.point_features = elems[1].toTensor();
        if (elems.size() > 2) enc.centers = elems[2].toTensor().to(torch::kFloat);
      } else {
        enc.tokens = out.toTensor();
      }
      if (enc.tokens.dim() != 3 || enc.tokens.size(2) != width_) {
        return absl::InvalidArgumentError(
            absl::StrCat("TorchScript point encoder returned tokens of shape ",
                         c10::str(enc.tokens.sizes()), ", expected [B, M, ", width_, "]"));
      }
      if (!enc.centers.defined()) {
        enc.centers = torch::zeros({enc.tokens.size(0), enc.tokens.size(1), 3});
      }
      enc.tokens = enc.tokens.to(torch::kFloat);
      return enc;
    } catch (const c10::Error& e) {
      return TorchError("TorchScript point encoder", e);
    }
  }
  int token_dim() const override { return width_; }
  absl::Status Save(const std::string&) const override { return absl::OkStatus(); }
  absl::Status Load(const std::string&) override { return absl::OkStatus(); }

 private:
  torch::jit::Module module_;
  int width_;
};

class BuiltinTextEncoder : public TextEncoder {
 public:
  explicit BuiltinTextEncoder(const TextEncoderConfig& config) : module_(config) {}
  absl::StatusOr<torch::Tensor> Encode(const torch::Tensor& ids,
                                       const torch::Tensor& valid) override {
    try {
      return module_->forward(ids, valid);
    } catch (const c10::Error& e) {
      return TorchError("text encoder", e);
    }
  }
  int dim() const override { return module_->embed_dim(); }
  TextTransformerImpl* builtin() override { return module_.get(); }
  absl::Status Save(const std::string& path) const override {
    try {
      torch::save(module_, path);
      return absl::OkStatus();
    } catch (const c10::Error& e) {
      return TorchError("saving text encoder", e);
    }
  }
  absl::Status Load(const std::string& path) override {
    try {
      torch::load(module_, path);
      return absl::OkStatus();
    } catch (const c10::Error& e) {
      return TorchError(("loading text encoder " + path).c_str(), e);
    }
  }

 private:
  TextTransformer module_;
};

class ScriptedTextEncoder : public TextEncoder {
 public:
  ScriptedTextEncoder(torch::jit::Module module, int width)
      : module_(std::move(module)), width_(width) {
    module_.eval();
  }
  absl::StatusOr<torch::Tensor> Encode(const torch::Tensor& ids,
                                       const torch::Tensor& valid) override {
    try {
      torch::NoGradGuard no_grad;  // frozen: never trained here
      auto out = module_.forward({ids, valid}).toTensor();
      if (out.dim() != 3 || out.size(2) != width_) {
        return absl::InvalidArgumentError(absl::StrCat("TorchScript text encoder returned shape ",
                                                       c10::str(out.sizes()), ", expected [B, T, ",
                                                       width_, "]"));
      }
      return out.to(torch::kFloat);
    } catch (const c10::Error& e) {
      return TorchError("TorchScript text encoder", e);
    }
  }
  int dim() const override { return width_; }
  absl::Status Save(const std::string&) const override { return absl::OkStatus(); }
  absl::Status Load(const std::string&) override { return absl::OkStatus(); }

 private:
  torch::jit::Module module_;
  int width_;
};

absl::StatusOr<torch::jit::Module> LoadScript(const std::string& path) {
  try {
    return torch::jit::load(path);
  } catch (const c10::Error& e) {
    return absl::NotFoundError(
        absl::StrCat("cannot load TorchScript module ", path, ": ", e.what_without_backtrace()));
  }
}

}  // namespace

absl::StatusOr<std::unique_ptr<PointEncoder>> MakePointEncoder(const PointEncoderConfig& config) {
  if (config.source.kind == "torchscript") {
    auto module = LoadScript(config.source.torchscript_path);
    if (!module.ok()) return module.status();
    return std::unique_ptr<PointEncoder>(
        new ScriptedPointEncoder(std::move(module).value(), config.width));
  }
  if (config.source.kind != "builtin") {
    return absl::InvalidArgumentError("unknown point encoder kind " + config.source.kind);
  }
  try {
    return std::unique_ptr<PointEncoder>(new BuiltinPointEncoder(config));
  } catch (const c10::Error& e) {
    return TorchError("building point encoder", e);
  }
}

absl::StatusOr<std::unique_ptr<TextEncoder>> MakeTextEncoder(const TextEncoderConfig& config) {
  if (config.source.kind == "torchscript") {
    auto module = LoadScript(config.source.torchscript_path);
    if (!module.ok()) return module.status();
    return std::unique_ptr<TextEncoder>(
        new ScriptedTextEncoder(std::move(module).value(), config.width));
  }
  if (config.source.kind != "builtin") {
    return absl::InvalidArgumentError("unknown text encoder kind " + config.source.kind);
  }
  if (config.vocab_size <= 0) {
    return absl::FailedPreconditionError("builtin text encoder needs a vocabulary (vocab_size)");
  }
  try {
    return std::unique_ptr<TextEncoder>(new BuiltinTextEncoder(config));
  } catch (const c10::Error& e) {
    return TorchError("building text encoder", e);
  }
}

std::vector<int64_t> ResampleIndices(int64_t p, int n) {
  std::vector<int64_t> idx(n);
  for (int i = 0; i < n; ++i) {
    idx[i] = p >= n ? (static_cast<int64_t>(i) * p) / n : i % p;
  }
  return idx;
}

}  // namespace negrasp::model
