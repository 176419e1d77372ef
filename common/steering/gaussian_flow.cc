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
  std::unique_ptr<GaussianFlowField> field(new GaussianFlowField());
  auto mean_a = ToRow(a.mean, "mean", false);
  if (!mean_a.ok()) return mean_a.status();
  auto std_a = ToRow(a.stddev, "stddev", true);
  if (!std_a.ok()) return std_a.status();
  auto mean_b = ToRow(b.mean, "mean", false);
  if (!mean_b.ok()) return mean_b.status();
  auto std_b = ToRow(b.stddev, "stddev", true);
  if (!std_b.ok()) return std_b.status();
  field->mean_a_ = *mean_a;
  field->std_a_ = *std_a;
  field->mean_b_ = *mean_b;
  field->std_b_ = *std_b;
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
                                                          const at::Tensor& rows_b) {
  if (x.dim() != 2 || x.size(1) != kStateDim) {
    return absl::InvalidArgumentError("GaussianFlowField: x must be [N, 60]");
  }
  ++calls_;
  rows_a_ += rows_a.numel();
  rows_b_ += rows_b.numel();
  const at::Tensor rb = rows_b.contiguous();
  b_rows_log_.emplace_back(rb.data_ptr<int64_t>(), rb.data_ptr<int64_t>() + rb.numel());
  VelocityBatch out;
  out.a = ExactVelocity(x.index_select(0, rows_a), t, mean_a_, std_a_);
  out.b = ExactVelocity(x.index_select(0, rows_b), t, mean_b_, std_b_);
  return out;
}

const at::Tensor& GaussianFlowField::mean(Prompt which) const {
  return which == Prompt::kA ? mean_a_ : mean_b_;
}
const at::Tensor& GaussianFlowField::stddev(Prompt which) const {
  return which == Prompt::kA ? std_a_ : std_b_;
}

}  // namespace negrasp::steering
