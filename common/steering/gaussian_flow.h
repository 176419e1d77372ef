#pragma once
// GaussianFlowField: a VelocityField whose velocity is known in closed form, so tests and
// benchmarks exercise the mathematics of steering rather than a trained network.
//
// Data x_1 ~ N(μ_p, diag σ_p²) per prompt p ∈ {A, B_1, ..., B_K} (K ≥ 1 negative prompts),
// noise x_0 ~ N(0, I), rectified path
// x_t = (1 − t) x_0 + t x_1. Per dimension (x_t, x_1 − x_0) is jointly Gaussian with
//   E[x_t] = t μ,  Var[x_t] = (1 − t)² + t² σ²,  E[x_1 − x_0] = μ,
//   Cov[x_1 − x_0, x_t] = t σ² − (1 − t),
// so the exact marginal velocity is the Gaussian conditional mean
//   v(x, t) = E[x_1 − x_0 | x_t = x] = μ + (t σ² − (1 − t)) / ((1 − t)² + t² σ²) · (x − t μ).
// Integrating dx/dt = v from x ~ N(0, I) at t = 0 lands on N(μ, diag σ²) at t = 1.
//
//   ASSIGN_OR_RETURN(auto field, GaussianFlowField::Create(target_a, target_b));
//   RunSteeredSampler(*field, config, codec, forbidden, object, geometry_fn);
//
// It also counts what it was asked to evaluate (calls, rows per prompt), which tests read to
// check that prompt B runs only where the gate fires. Not thread-safe (the counters).

#include <ATen/core/Tensor.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "common/steering/steering.h"

namespace negrasp::steering {

struct GaussianTarget {
  std::vector<float> mean;    // [60] μ.
  std::vector<float> stddev;  // [60] σ > 0.
};

class GaussianFlowField : public VelocityField {
 public:
  // REQUIRES: 60 finite means and 60 finite positive standard deviations per target.
  static absl::StatusOr<std::unique_ptr<GaussianFlowField>> Create(GaussianTarget a,
                                                                   GaussianTarget b);
  // One negative prompt B_k per entry of `negatives` (non-empty), in that order.
  static absl::StatusOr<std::unique_ptr<GaussianFlowField>> Create(
      GaussianTarget a, std::vector<GaussianTarget> negatives);

  // The closed-form velocity above for every row of x ([N, 60]).
  static at::Tensor ExactVelocity(const at::Tensor& x, float t, const at::Tensor& mean,
                                  const at::Tensor& stddev);

  // INVALID_ARGUMENT when rows_b has more entries than the field has negative prompts.
  absl::StatusOr<VelocityBatch> Velocity(const at::Tensor& x, float t, const at::Tensor& rows_a,
                                         const std::vector<at::Tensor>& rows_b) override;

  int calls() const { return calls_; }
  int64_t rows_a() const { return rows_a_; }
  int64_t rows_b() const { return rows_b_; }  // under every negative prompt.
  // The rows evaluated under B_k in every call, in call order (empty vectors for calls without
  // it).
  const std::vector<std::vector<int64_t>>& b_rows_log(int k = 0) const { return b_rows_log_[k]; }
  // B means B_1.
  const at::Tensor& mean(Prompt which) const;
  const at::Tensor& stddev(Prompt which) const;

 private:
  GaussianFlowField() = default;

  at::Tensor mean_a_, std_a_;               // [1, 60] each.
  std::vector<at::Tensor> mean_b_, std_b_;  // per negative prompt, [1, 60] each.
  int calls_ = 0;
  int64_t rows_a_ = 0;
  int64_t rows_b_ = 0;
  std::vector<std::vector<std::vector<int64_t>>> b_rows_log_;  // [K][calls][rows]
};

}  // namespace negrasp::steering
