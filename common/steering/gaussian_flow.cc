#include "common/steering/gaussian_flow.h"

#include <torch/torch.h>

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"

namespace negrasp::steering {

namespace {

absl::StatusOr<at::Tensor> ToRow(const std::vector<float>& values, const char* name,
                                 bool positive) {
  if (values.size() != kStateDim) {
    return absl::InvalidArgumentError(absl::StrCat("GaussianTarget.", name, " must have ",
                                                   kStateDim, " entries, got ", values.size()));
  }
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]) || (positive && !(values[i] > 0.f))) {
      return absl::InvalidArgumentError(absl::StrCat("GaussianTarget.", name, "[", i,
                                                     "] must be finite", positive ? " and > 0" : "",
                                                     ", got ", values[i]));
    }
  }
  return torch::tensor(values, torch::kFloat).reshape({1, kStateDim});
}

}  // namespace

absl::StatusOr<std::unique_ptr<GaussianFlowField>> GaussianFlowField::Create(GaussianTarget a,
                                                                             GaussianTarget b) {
  std::vector<GaussianTarget> negatives;
  negatives.push_back(std::move(b));
  return Create(std::move(a), std::move(negatives));
}

absl::StatusOr<std::unique_ptr<GaussianFlowField>> GaussianFlowField::Create(
    GaussianTarget a, std::vector<GaussianTarget> negatives) {
  if (negatives.empty()) {
    return absl::InvalidArgumentError("GaussianFlowField: at least one negative prompt");
  }
  std::unique_ptr<GaussianFlowField> field(new GaussianFlowField());
  auto mean_a = ToRow(a.mean, "mean", false);
  if (!mean_a.ok()) return mean_a.status();
  auto std_a = ToRow(a.stddev, "stddev", true);
  if (!std_a.ok()) return std_a.status();
  field->mean_a_ = *mean_a;
  field->std_a_ = *std_a;
  for (const GaussianTarget& b : negatives) {
    auto mean_b = ToRow(b.mean, "mean", false);
    if (!mean_b.ok()) return mean_b.status();
    auto std_b = ToRow(b.stddev, "stddev", true);
    if (!std_b.ok()) return std_b.status();
    field->mean_b_.push_back(*mean_b);
    field->std_b_.push_back(*std_b);
  }
  field->b_rows_log_.resize(negatives.size());
  return field;
}

at::Tensor GaussianFlowField::ExactVelocity(const at::Tensor& x, float t, const at::Tensor& mean,
                                            const at::Tensor& stddev) {
  const at::Tensor var = stddev * stddev;
  const float s = 1.f - t;
  const at::Tensor gain = (t * var - s) / (s * s + t * t * var);
  return mean + gain * (x - t * mean);
}

absl::StatusOr<VelocityBatch> GaussianFlowField::Velocity(const at::Tensor& x, float t,
                                                          const at::Tensor& rows_a,
                                                          const std::vector<at::Tensor>& rows_b) {
  if (x.dim() != 2 || x.size(1) != kStateDim) {
    return absl::InvalidArgumentError("GaussianFlowField: x must be [N, 60]");
  }
  if (rows_b.size() > mean_b_.size()) {
    return absl::InvalidArgumentError(absl::StrCat("GaussianFlowField: ", rows_b.size(),
                                                   " negative row sets for ", mean_b_.size(),
                                                   " negative prompts"));
  }
  ++calls_;
  rows_a_ += rows_a.numel();
  VelocityBatch out;
  out.a = ExactVelocity(x.index_select(0, rows_a), t, mean_a_, std_a_);
  for (size_t k = 0; k < mean_b_.size(); ++k) {
    const at::Tensor rb =
        k < rows_b.size() ? rows_b[k].contiguous() : torch::empty({0}, torch::kLong);
    rows_b_ += rb.numel();
    b_rows_log_[k].emplace_back(rb.data_ptr<int64_t>(), rb.data_ptr<int64_t>() + rb.numel());
    if (k < rows_b.size())
      out.b.push_back(ExactVelocity(x.index_select(0, rb), t, mean_b_[k], std_b_[k]));
  }
  return out;
}

const at::Tensor& GaussianFlowField::mean(Prompt which) const {
  return which == Prompt::kA ? mean_a_ : mean_b_[0];
}
const at::Tensor& GaussianFlowField::stddev(Prompt which) const {
  return which == Prompt::kA ? std_a_ : std_b_[0];
}

}  // namespace negrasp::steering
