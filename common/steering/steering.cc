#include "common/steering/steering.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/status/status_macros.h"

namespace negrasp::steering {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Accumulates wall-clock seconds into one StageTimings field while alive.
class StageTimer {
 public:
  explicit StageTimer(double* sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    *sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double* sink_;
  std::chrono::steady_clock::time_point start_;
};

at::Tensor EmptyRows() { return torch::empty({0}, torch::kLong); }

at::Tensor RowsTensor(const std::vector<int64_t>& rows) {
  if (rows.empty()) return EmptyRows();
  return torch::from_blob(const_cast<int64_t*>(rows.data()), {static_cast<int64_t>(rows.size())},
                          torch::kLong)
      .clone();
}

// Brings a velocity from the field to [rows, 60] CPU float32 contiguous, or explains why not.
absl::StatusOr<at::Tensor> CheckVelocity(const at::Tensor& v, int64_t rows, const char* which) {
  if (rows == 0) return torch::empty({0, kStateDim}, torch::kFloat);
  if (!v.defined()) {
    return absl::InternalError(
        absl::StrCat("VelocityField returned no prompt-", which, " velocity for ", rows, " rows"));
  }
  if (v.dim() != 2 || v.size(0) != rows || v.size(1) != kStateDim) {
    return absl::InternalError(absl::StrCat("VelocityField returned prompt-", which,
                                            " velocity of shape ", c10::str(v.sizes()),
                                            ", expected [", rows, ", ", kStateDim, "]"));
  }
  return v.to(torch::kCPU, torch::kFloat).contiguous();
}

}  // namespace

// ---------------------------------------------------------------------------------------------

StackedRows StackPromptRows(const at::Tensor& rows_a, const std::vector<at::Tensor>& rows_b) {
  StackedRows out;
  std::vector<at::Tensor> pieces;
  for (size_t p = 0; p <= rows_b.size(); ++p) {
    const at::Tensor& rows = p == 0 ? rows_a : rows_b[p - 1];
    const int64_t m = rows.defined() ? rows.numel() : 0;
    out.counts.push_back(m);
    if (m == 0) continue;
    pieces.push_back(rows.to(torch::kLong).reshape({m}));
    out.prompt_of_row.insert(out.prompt_of_row.end(), m, static_cast<int>(p));
  }
  out.rows = pieces.empty() ? EmptyRows() : torch::cat(pieces, 0);
  return out;
}

VelocityBatch SplitStackedVelocity(const at::Tensor& v, const StackedRows& stacked) {
  VelocityBatch out;
  out.b.resize(stacked.counts.empty() ? 0 : stacked.counts.size() - 1);
  int64_t offset = 0;
  for (size_t p = 0; p < stacked.counts.size(); ++p) {
    if (stacked.counts[p] == 0) continue;
    at::Tensor slice = v.narrow(0, offset, stacked.counts[p]);
    if (p == 0) {
      out.a = slice;
    } else {
      out.b[p - 1] = slice;
    }
    offset += stacked.counts[p];
  }
  return out;
}

at::Generator MakeSteeringGenerator(uint64_t seed) { return at::detail::createCPUGenerator(seed); }

at::Tensor DenormaliseStates(const at::Tensor& x, const StateCodec& codec) {
  if (codec.is_identity()) return x.clone();
  auto mean =
      torch::from_blob(const_cast<float*>(codec.mean().data()), {1, kStateDim}, torch::kFloat);
  auto std =
      torch::from_blob(const_cast<float*>(codec.std().data()), {1, kStateDim}, torch::kFloat);
  return x * std + mean;
}

at::Tensor LookaheadContacts(const at::Tensor& x, const at::Tensor& v_a, float t) {
  // Eq. 2: one Euler step to t = 1 along the rectified path, contact channels only.
  return (x.narrow(1, kContactOffset, kContactDim) +
          (1.f - t) * v_a.narrow(1, kContactOffset, kContactDim))
      .contiguous();
}

std::vector<float> ContactSetDistance(const at::Tensor& contacts, const StateCodec& codec,
                                      const geometry::PointKdTree& set) {
  const at::Tensor c = contacts.to(torch::kFloat).contiguous();
  const int64_t n = c.size(0);
  const float* data = c.data_ptr<float>();
  std::vector<float> out(n, kInf);
  for (int64_t k = 0; k < n; ++k) {
    const float* row = data + k * kContactDim;
    float best = kInf;
    for (int s = 0; s < kNumContactSlots; ++s) {
      const int base = s * kContactSlotDim;
      const int dim = kContactOffset + base;
      const float occupancy = codec.Denormalise(dim + 3, row[base + 3]);
      if (!(occupancy > kOccupiedThreshold)) continue;  // unoccupied (or NaN) slots never count.
      const Eigen::Vector3f p(codec.Denormalise(dim, row[base]),
                              codec.Denormalise(dim + 1, row[base + 1]),
                              codec.Denormalise(dim + 2, row[base + 2]));
      if (!p.allFinite()) {
        best = kNaN;
        break;
      }
      best = std::min(best, set.NearestDistance(p));
    }
    out[k] = best;
  }
  return out;
}

at::Tensor Orth(const at::Tensor& g, const at::Tensor& a) {
  // Per-row projection (dim 1), so particles never mix (Perp-Neg; docs/reference.md,
  // Steering).
  const at::Tensor dot = (g * a).sum(1, /*keepdim=*/true);
  const at::Tensor norm2 = (a * a).sum(1, /*keepdim=*/true);
  const at::Tensor coef =
      torch::where(norm2 > 0, dot / norm2.clamp_min(std::numeric_limits<float>::min()),
                   torch::zeros_like(norm2));
  return g - coef * a;
}

at::Tensor PerpendicularGuidance(const at::Tensor& v_c_a, const at::Tensor& v_c_b) {
  return Orth(v_c_a - v_c_b, v_c_a);
}

at::Tensor GatedRows(const std::vector<float>& forbidden_distance_m, float gate_m) {
  std::vector<int64_t> rows;
  for (size_t k = 0; k < forbidden_distance_m.size(); ++k) {
    if (forbidden_distance_m[k] < gate_m) rows.push_back(static_cast<int64_t>(k));  // NaN: no.
  }
  return RowsTensor(rows);
}

bool InGuidanceWindow(const SteeringConfig& config, int step) {
  return config.enable_guidance && step >= config.window_lo && step <= config.window_hi;
}

at::Tensor ApplyGatedGuidance(const at::Tensor& v_a, const at::Tensor& v_b_rows,
                              const at::Tensor& rows, float w) {
  if (rows.numel() == 0) return v_a;
  at::Tensor guided = v_a.index_select(0, rows);  // a fresh copy of the gated rows.
  const at::Tensor v_c_a = guided.narrow(1, kContactOffset, kContactDim);
  const at::Tensor v_c_b = v_b_rows.narrow(1, kContactOffset, kContactDim);
  // Eq. 3, contact channels only: the pose stays under prompt A's conditional velocity.
  const at::Tensor new_c = v_c_a + w * PerpendicularGuidance(v_c_a, v_c_b);
  guided.narrow(1, kContactOffset, kContactDim).copy_(new_c);
  at::Tensor out = v_a.clone();
  out.index_copy_(0, rows, guided);
  return out;
}

at::Tensor ApplySummedGatedGuidance(const at::Tensor& v_a, const std::vector<at::Tensor>& v_b_rows,
                                    const std::vector<at::Tensor>& rows, float w) {
  at::Tensor out = v_a;  // cloned before the first write.
  bool copied = false;
  for (size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].numel() == 0) continue;
    if (!copied) {
      out = v_a.clone();
      copied = true;
    }
    // The rows as guided so far (earlier parts' terms included), a fresh copy; each term's orth
    // is taken against the unguided v_c^A.
    at::Tensor guided = out.index_select(0, rows[k]);
    const at::Tensor v_c_a = v_a.index_select(0, rows[k]).narrow(1, kContactOffset, kContactDim);
    const at::Tensor v_c_b = v_b_rows[k].narrow(1, kContactOffset, kContactDim);
    const at::Tensor v_c = guided.narrow(1, kContactOffset, kContactDim);
    const at::Tensor new_c = v_c + w * PerpendicularGuidance(v_c_a, v_c_b);
    v_c.copy_(new_c);
    out.index_copy_(0, rows[k], guided);
  }
  return out;
}

float Psi(float distance_m, float saturation_m) {
  if (std::isnan(distance_m)) return kNaN;
  const float r = distance_m / saturation_m;
  if (r >= 1.f) return 1.f;  // includes +inf.
  if (r <= 0.f) return 0.f;
  return r;
}

std::vector<float> Potential(const std::vector<float>& forbidden_distance_m,
                             const std::vector<float>& object_distance_m, float tau_m,
                             float delta_m) {
  std::vector<float> phi(forbidden_distance_m.size());
  for (size_t k = 0; k < phi.size(); ++k) {
    phi[k] = 0.5f * Psi(forbidden_distance_m[k], tau_m) +
             0.5f * (1.f - Psi(object_distance_m[k], delta_m));
  }
  return phi;
}

std::vector<double> MaxPotentialWeights(const std::vector<float>& phi_max, float lambda) {
  const size_t n = phi_max.size();
  std::vector<double> w(n, 0.0);
  if (n == 0) return w;
  double top = -std::numeric_limits<double>::infinity();
  for (float p : phi_max) {
    if (!std::isnan(p)) top = std::max(top, static_cast<double>(p));
  }
  double sum = 0.0;
  if (std::isfinite(top)) {
    for (size_t k = 0; k < n; ++k) {
      const double e = std::exp(static_cast<double>(lambda) * (phi_max[k] - top));
      w[k] = std::isnan(e) ? 0.0 : std::clamp(e, 0.0, 1.0);  // FK steering: NaN → 0.
      sum += w[k];
    }
  }
  if (!(sum > 0.0)) {
    std::fill(w.begin(), w.end(), 1.0 / static_cast<double>(n));
    return w;
  }
  for (double& x : w) x /= sum;
  return w;
}

double EffectiveSampleSize(const std::vector<double>& weights) {
  double sum = 0.0, sum_sq = 0.0;
  for (double w : weights) {
    sum += w;
    sum_sq += w * w;
  }
  return sum_sq > 0.0 ? (sum * sum) / sum_sq : 0.0;
}

std::vector<int64_t> DrawAncestors(const std::vector<double>& weights, at::Generator& generator,
                                   ResamplingScheme scheme) {
  const int64_t n = static_cast<int64_t>(weights.size());
  if (scheme == ResamplingScheme::kSystematic) {
    // One offset u ~ U[0, 1) from the request's generator; ancestor i is the first particle whose
    // cumulative weight exceeds (i + u) / N of the total.
    const double u = torch::rand({1}, generator, torch::kDouble).item<double>();
    double total = 0.0;
    for (double w : weights) total += w;
    std::vector<int64_t> ancestors(n);
    double cumulative = weights.empty() ? 0.0 : weights[0];
    int64_t j = 0;
    for (int64_t i = 0; i < n; ++i) {
      const double position = (static_cast<double>(i) + u) / static_cast<double>(n) * total;
      while (j + 1 < n && cumulative <= position) cumulative += weights[++j];
      ancestors[i] = j;
    }
    // Rounding can carry the last positions past the final positive weight.
    for (int64_t i = n - 1; i >= 0 && weights[ancestors[i]] <= 0.0; --i) {
      int64_t k = ancestors[i];
      while (k > 0 && weights[k] <= 0.0) --k;
      ancestors[i] = k;
    }
    return ancestors;
  }
  const at::Tensor w =
      torch::from_blob(const_cast<double*>(weights.data()), {n}, torch::kDouble).clone();
  const at::Tensor drawn =
      std::get<0>(torch::multinomial(w, n, /*replacement=*/true, generator).sort());
  std::vector<int64_t> ancestors(drawn.data_ptr<int64_t>(), drawn.data_ptr<int64_t>() + n);
  return ancestors;
}

absl::StatusOr<std::vector<int64_t>> Resample(const std::vector<double>& weights,
                                              ResamplingScheme scheme, at::Generator& generator,
                                              ParticleSet* particles) {
  const int64_t n = particles->x.size(0);
  if (static_cast<int64_t>(weights.size()) != n ||
      static_cast<int64_t>(particles->phi_max.size()) != n || particles->v.size(0) != n) {
    return absl::InvalidArgumentError(
        absl::StrCat("Resample: sizes disagree: weights ", weights.size(), ", x ", n, ", v ",
                     particles->v.size(0), ", phi_max ", particles->phi_max.size()));
  }
  double sum = 0.0;
  for (double w : weights) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      return absl::InvalidArgumentError("Resample: weights must be finite and >= 0");
    }
    sum += w;
  }
  if (!(sum > 0.0)) {
    return absl::InvalidArgumentError("Resample: weights sum to zero");
  }
  std::vector<int64_t> ancestors = DrawAncestors(weights, generator, scheme);
  const at::Tensor index = RowsTensor(ancestors);
  particles->x = particles->x.index_select(0, index);
  particles->v = particles->v.index_select(0, index);
  std::vector<float> phi(n);
  for (int64_t k = 0; k < n; ++k) phi[k] = particles->phi_max[ancestors[k]];
  particles->phi_max = std::move(phi);  // Φ_max travels with the particle (FK steering).
  return ancestors;
}

at::Tensor EulerStep(const at::Tensor& x, const at::Tensor& v, float dt) { return x + v * dt; }

at::Tensor ChurnStep(const at::Tensor& x, const at::Tensor& v, float t, float dt, float eta,
                     at::Generator& generator) {
  if (eta == 0.f) return EulerStep(x, v, dt);  // exactly the ODE, no draw (Eq. 6 at η = 0).
  // ε̂ = x − t v: the noise endpoint x_0 implied by the rectified path, over the full state.
  const at::Tensor eps_hat = x - t * v;
  const at::Tensor noise = at::randn(x.sizes(), generator, x.options());
  // σ(t)² dt = 2η(1 − t) dt; the drift −η ε̂ = (σ²/2) ∇log p_t keeps the marginal p_t.
  const float sigma = std::sqrt(2.f * eta * (1.f - t) * dt);
  return x + (v - eta * eps_hat) * dt + sigma * noise;
}

int CountUniqueParticles(const at::Tensor& x, float tolerance) {
  const at::Tensor c = x.to(torch::kFloat).contiguous();
  const int64_t n = c.size(0);
  if (n == 0) return 0;
  const int64_t d = c.numel() / n;
  const float* base = c.data_ptr<float>();
  // Greedy: each row joins the first representative within `tolerance`, else becomes one.
  std::vector<const float*> representatives;
  for (int64_t k = 0; k < n; ++k) {
    const float* row = base + k * d;
    bool matched = false;
    for (const float* r : representatives) {
      int64_t j = 0;
      while (j < d && (std::fabs(row[j] - r[j]) <= tolerance || (row[j] == r[j]))) ++j;
      if (j == d) {
        matched = true;
        break;
      }
    }
    if (!matched) representatives.push_back(row);
  }
  return static_cast<int>(representatives.size());
}

FinalGeometryFn MakeContactProxyGeometryFn(const geometry::PointKdTree& forbidden,
                                           const geometry::PointKdTree& object) {
  return [&forbidden,
          &object](const at::Tensor& states) -> absl::StatusOr<std::vector<ParticleGeometry>> {
    if (states.dim() != 2 || states.size(1) != kStateDim) {
      return absl::InvalidArgumentError("contact proxy geometry: states must be [N, 60]");
    }
    const at::Tensor c = states.to(torch::kFloat).contiguous();
    const float* data = c.data_ptr<float>();
    std::vector<ParticleGeometry> out(c.size(0));
    for (int64_t k = 0; k < c.size(0); ++k) {
      const float* slots = data + k * kStateDim + kContactOffset;
      float clearance = kInf;
      double object_sum = 0.0;
      int occupied = 0;
      for (int s = 0; s < kNumContactSlots; ++s) {
        const float* slot = slots + s * kContactSlotDim;
        if (!(slot[3] > kOccupiedThreshold)) continue;
        const Eigen::Vector3f p(slot[0], slot[1], slot[2]);
        if (!p.allFinite()) {
          clearance = kNaN;
          object_sum = kNaN;
          occupied = 1;
          break;
        }
        clearance = std::min(clearance, forbidden.NearestDistance(p));
        object_sum += object.NearestDistance(p);
        ++occupied;
      }
      out[k].clearance_m = clearance;
      out[k].object_distance_m = occupied > 0 ? static_cast<float>(object_sum / occupied) : kInf;
    }
    return out;
  };
}

// ---------------------------------------------------------------------------------------------

namespace {

absl::StatusOr<SteeringResult> RunSteeredSamplerImpl(
    VelocityField& field, const SteeringConfig& config, const StateCodec& codec,
    const geometry::PointKdTree& forbidden, const geometry::PointKdTree& object,
    const FinalGeometryFn& final_geometry, const SamplerOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int n = config.num_particles;
  const int num_steps = config.num_steps;
  const float dt = 1.f / static_cast<float>(num_steps);
  const bool b_with_a = options.b_pass == SamplerOptions::BPass::kWithA;

  SteeringResult result;
  SteeringDiagnostics& diag = result.diagnostics;
  StageTimings& timings = diag.timings;
  diag.unique_particles.reserve(num_steps);
  diag.guidance_fire_rate.reserve(num_steps);
  diag.phi.reserve(num_steps);
  diag.forbidden_distance_m.reserve(num_steps);
  if (options.record_lookahead) diag.lookahead_contacts.reserve(num_steps);

  at::Generator generator = MakeSteeringGenerator(config.seed);
  const at::Tensor all_rows = torch::arange(static_cast<int64_t>(n), torch::kLong);
  const at::Tensor no_rows = EmptyRows();

  // Algorithm 1 line 1: x ~ N(0, I), Φ_max ← 0.
  ParticleSet particles;
  particles.x = at::randn({n, kStateDim}, generator, torch::kFloat);
  particles.phi_max.assign(n, 0.f);

  // The regions of the negative prompts B_k (one, F itself, unless the caller gave several).
  const std::vector<const geometry::PointKdTree*> regions =
      options.negative_regions.empty() ? std::vector<const geometry::PointKdTree*>{&forbidden}
                                       : options.negative_regions;
  const size_t num_negatives = regions.size();
  const std::vector<at::Tensor> no_b_rows;
  const std::vector<at::Tensor> all_b_rows(num_negatives, all_rows);

  auto call_field = [&](const at::Tensor& rows_a, const std::vector<at::Tensor>& rows_b,
                        float t) -> absl::StatusOr<VelocityBatch> {
    StageTimer timer(&timings.model_s);
    ASSIGN_OR_RETURN(VelocityBatch out, field.Velocity(particles.x, t, rows_a, rows_b));
    ++diag.model_calls;
    diag.model_rows_a += rows_a.numel();
    ASSIGN_OR_RETURN(out.a, CheckVelocity(out.a, rows_a.numel(), "A"));
    if (out.b.size() < rows_b.size()) out.b.resize(rows_b.size());
    for (size_t k = 0; k < rows_b.size(); ++k) {
      diag.model_rows_b += rows_b[k].numel();
      ASSIGN_OR_RETURN(out.b[k], CheckVelocity(out.b[k], rows_b[k].numel(), "B"));
    }
    return out;
  };

  size_t next_resample = 0;  // index into config.resample_steps.
  for (int i = 0; i < num_steps; ++i) {
    if (options.before_step) RETURN_IF_ERROR(options.before_step(i));
    const float t = static_cast<float>(i) * dt;  // line 3.
    // Prompt B is needed only where guidance can change v (in the window, w > 0).
    const bool guidance_active = InGuidanceWindow(config, i) && config.guidance_weight > 0.f;
    const bool speculative_b = guidance_active && b_with_a;

    // Line 4: v ← v_θ(x, t; A) (and, with kWithA, prompt B for everyone in the same pass).
    ASSIGN_OR_RETURN(VelocityBatch velocity,
                     call_field(all_rows, speculative_b ? all_b_rows : no_b_rows, t));
    particles.v = velocity.a;

    // Line 5: look-ahead from the UNGUIDED v^A (Eq. 2), then its distances and Φ (Eq. 4).
    at::Tensor lookahead;
    {
      StageTimer timer(&timings.guidance_s);
      lookahead = LookaheadContacts(particles.x, particles.v, t);
    }
    if (options.record_lookahead) {
      diag.lookahead_contacts.push_back(
          DenormaliseStates(torch::cat({particles.x.narrow(1, 0, kGraspDim), lookahead}, 1), codec)
              .narrow(1, kContactOffset, kContactDim)
              .contiguous());
    }
    std::vector<float> d_forbidden, d_object, phi;
    {
      StageTimer timer(&timings.distances_s);
      d_forbidden = ContactSetDistance(lookahead, codec, forbidden);
      d_object = ContactSetDistance(lookahead, codec, object);
      phi = Potential(d_forbidden, d_object, config.tau_m, config.delta_m);
    }

    // Lines 6-9: gated perpendicular guidance (Eq. 3), prompt B only for gated rows; with K
    // forbidden parts one term per part, gated by that part's own region.
    float fire_rate = 0.f;
    if (InGuidanceWindow(config, i)) {
      std::vector<at::Tensor> rows(num_negatives);
      std::vector<bool> gated_any(n, false);
      int64_t gated_rows = 0, fired = 0;
      for (size_t k = 0; k < num_negatives; ++k) {
        std::vector<float> d_part;
        if (regions[k] != &forbidden) {
          StageTimer timer(&timings.distances_s);
          d_part = ContactSetDistance(lookahead, codec, *regions[k]);
        }
        StageTimer timer(&timings.guidance_s);
        rows[k] = GatedRows(regions[k] == &forbidden ? d_forbidden : d_part, config.gate_m);
        gated_rows += rows[k].numel();
        const int64_t* r = rows[k].data_ptr<int64_t>();
        for (int64_t j = 0; j < rows[k].numel(); ++j) {
          if (!gated_any[r[j]]) ++fired;
          gated_any[r[j]] = true;
        }
      }
      fire_rate = static_cast<float>(fired) / static_cast<float>(n);
      if (guidance_active && gated_rows > 0) {
        std::vector<at::Tensor> v_b_rows(num_negatives);
        if (speculative_b) {
          for (size_t k = 0; k < num_negatives; ++k) {
            v_b_rows[k] = velocity.b[k].index_select(0, rows[k]);
          }
        } else {
          ASSIGN_OR_RETURN(VelocityBatch vb, call_field(no_rows, rows, t));
          v_b_rows = std::move(vb.b);
        }
        StageTimer timer(&timings.guidance_s);
        particles.v = ApplySummedGatedGuidance(particles.v, v_b_rows, rows, config.guidance_weight);
      }
    }
    diag.guidance_fire_rate.push_back(fire_rate);

    // Lines 11-14: at i ∈ R, Φ_max ← max(Φ_max, Φ(x̂_c)), then resample x, v (Eq. 5).
    if (next_resample < config.resample_steps.size() && config.resample_steps[next_resample] == i) {
      ++next_resample;
      StageTimer timer(&timings.resampling_s);
      for (int k = 0; k < n; ++k) {
        // NaN Φ (non-finite contacts) poisons Φ_max, which then weighs 0 (Eq. 5, NaN → 0).
        particles.phi_max[k] = std::isnan(phi[k]) ? kNaN : std::max(particles.phi_max[k], phi[k]);
      }
      if (config.enable_resampling) {
        ResamplingEvent event;
        event.step = i;
        event.phi_max = particles.phi_max;
        event.weights = MaxPotentialWeights(particles.phi_max, config.lambda);
        event.ess = EffectiveSampleSize(event.weights);
        ASSIGN_OR_RETURN(event.ancestors,
                         Resample(event.weights, config.resampling, generator, &particles));
        std::vector<int64_t> distinct = event.ancestors;
        distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
        event.unique_ancestors = static_cast<int>(distinct.size());
        diag.resampling.push_back(std::move(event));
      }
    }
    diag.phi.push_back(std::move(phi));
    diag.forbidden_distance_m.push_back(std::move(d_forbidden));

    // Line 15: churn (Eq. 6); η = 0 is the Euler step.
    StageTimer timer(&timings.integration_s);
    particles.x = ChurnStep(particles.x, particles.v, t, dt, config.churn_eta, generator);
    diag.unique_particles.push_back(CountUniqueParticles(particles.x));
  }

  // Line 17: final selection on the caller's forward-kinematics geometry.
  {
    StageTimer timer(&timings.selection_s);
    result.states = particles.x;
    result.states_denormalised = DenormaliseStates(particles.x, codec);
    ASSIGN_OR_RETURN(diag.final_geometry, final_geometry(result.states_denormalised));
    if (static_cast<int>(diag.final_geometry.size()) != n) {
      return absl::InternalError(absl::StrCat("FinalGeometryFn returned ",
                                              diag.final_geometry.size(), " entries for ", n,
                                              " particles"));
    }
    ASSIGN_OR_RETURN(result.selection,
                     SelectBest(diag.final_geometry, config.margin_m, config.margin_relaxations));
    result.selected = result.selection.index;
  }
  result.phi_max = particles.phi_max;
  timings.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

absl::StatusOr<SteeringResult> RunSteeredSampler(VelocityField& field, const SteeringConfig& config,
                                                 const StateCodec& codec,
                                                 const geometry::PointKdTree& forbidden,
                                                 const geometry::PointKdTree& object,
                                                 const FinalGeometryFn& final_geometry,
                                                 const SamplerOptions& options) {
  RETURN_IF_ERROR(ValidateSteeringConfig(config));
  if (!final_geometry) {
    return absl::InvalidArgumentError("RunSteeredSampler: final_geometry function is empty");
  }
  try {
    return RunSteeredSamplerImpl(field, config, codec, forbidden, object, final_geometry, options);
  } catch (const c10::Error& e) {
    return absl::InternalError(
        absl::StrCat("steering: libtorch error: ", e.what_without_backtrace()));
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat("steering: ", e.what()));
  }
}

}  // namespace negrasp::steering
