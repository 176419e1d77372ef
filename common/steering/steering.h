#pragma once
// Algorithm 1 of the paper (Sec. 3.3-3.4): inference-time steering of a flow-matching grasp
// generator away from a forbidden region F, independent of any particular network.
//
// A request runs N particles x ∈ R^60 (layout in state_codec.h, the model's normalised space)
// from noise (t = 0) to data (t = 1) in S Euler steps. Each step i:
//   v      ← v_θ(x, t; A)                                   prompt A, all particles
//   x̂_c    ← x_c + (1 − t) v_c                               LookaheadContacts, Eq. 2 (unguided v)
//   if i ∈ [lo, hi]:
//     v_c  ← v_c + w 1[d(x̂_c, F) < gate] orth(v_c − v_c^B, v_c)   ApplyGatedGuidance, Eq. 3;
//                                                                    prompt B only for gated rows
//     (K forbidden parts, SamplerOptions::negative_regions: the sum over k of the same term under
//      prompt B_k, gated by d(x̂_c, F_k)                        ApplySummedGatedGuidance)
//   if i ∈ R:
//     Φ_max ← max(Φ_max, Φ(x̂_c))                             Potential, Eq. 4
//     x, v, Φ_max ← Resample(exp(λ Φ_max))                   MaxPotentialWeights, Eq. 5
//   x ← x + (v − η ε̂) dt + sqrt(2η(1 − t) dt) ε             ChurnStep, Eq. 6
// then SelectBest (final_selection.h) on the caller's forward-kinematics clearances.
//
//   MyDitField field(model, prompt_a, prompt_b, geometry_tokens);   // implements VelocityField
//   geometry::PointKdTree forbidden(f_points), object(o_points);     // once per request
//   ASSIGN_OR_RETURN(SteeringResult r,
//                    RunSteeredSampler(field, ConfigForMode(SteeringMode::kFull), codec,
//                                      forbidden, object, fk_geometry_fn));
//   pose = r.states_denormalised[r.selected];
//
// Conventions. Tensors are CPU float32 (at::Tensor is torch::Tensor). Distances are metres and
// are measured on de-normalised contacts; only OCCUPIED slots (de-normalised occupancy > 0.5)
// count. A particle with no occupied slot has d = +inf to every set: the gate never fires for it
// and Φ = ½·1 + ½·(1 − 1) = ½ (no evidence of a violation, none of contact either). An empty F or
// O also gives d = +inf. A non-finite occupied contact gives d = NaN: no gate, Φ = NaN, weight 0.
//
// Randomness comes from one CPU generator seeded with config.seed, drawn in a fixed order: the
// initial state x ~ N(0, I) as randn({N, 60}) first, then per step the resampling draw (if any)
// and the churn noise randn({N, 60}) (only when η > 0). Same seed, same result, bit for bit.
//
// Not a model and not a hand: the network sits behind VelocityField, forward kinematics behind
// FinalGeometryFn. Disabling guidance when prompt B is empty is the caller's choice
// (config.enable_guidance = false).
//
// Thread safety: RunSteeredSampler keeps all state on its stack; concurrent requests are safe as
// long as each has its own VelocityField (or a thread-safe one).

#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/geometry/point_kdtree.h"
#include "common/steering/final_selection.h"
#include "common/steering/state_codec.h"
#include "common/steering/steering_config.h"

namespace negrasp::steering {

// ---------------------------------------------------------------------------------------------
// The network boundary.

// A: the positive rewrite, the only text the generator conditions on. B: "Grasp the {category}
// by the {forbidden part}" (paper Sec. 3.2), used only for guidance; with several forbidden parts
// there is one B_k per part (B_1 = B).
enum class Prompt { kA, kB };

// v_θ for prompt A and every negative prompt B_k of one evaluation.
struct VelocityBatch {
  at::Tensor a;  // [len(rows_a), 60] v_θ(x[rows_a], t; A); undefined or empty when rows_a is.
  // One per entry of rows_b: [len(rows_b[k]), 60] v_θ(x[rows_b[k]], t; B_k); an entry may be
  // undefined or empty when its rows are (and the vector empty when rows_b is).
  std::vector<at::Tensor> b;
};

// The velocity field v_θ(x, t; prompt) of one request, with its prompts A and B and its geometry
// already bound (a DiT with memory keys/values cached once per request, or an analytic flow).
class VelocityField {
 public:
  virtual ~VelocityField() = default;

  // Evaluates prompt A on the particles `rows_a` and negative prompt B_k on `rows_b[k]` (int64
  // 1-D CPU index tensors into x, any may be empty, rows may appear in several). rows_b has one
  // entry per negative prompt the field was built with, or none. An implementation should run
  // them all in ONE batched forward pass (stack x[rows_a] under A and each x[rows_b[k]] under
  // B_k), so the sampler's SamplerOptions::BPass::kWithA costs one call per step.
  // REQUIRES: x is [N, 60] float32 CPU contiguous, 0 <= t < 1.
  // Returns tensors convertible to CPU float32 of the shapes above; any error aborts the request.
  virtual absl::StatusOr<VelocityBatch> Velocity(const at::Tensor& x, float t,
                                                 const at::Tensor& rows_a,
                                                 const std::vector<at::Tensor>& rows_b) = 0;
};

// For a VelocityField that runs every prompt in one forward: the rows to evaluate, rows_a then
// each rows_b[k] concatenated (x.index_select(0, rows) is the batch), the prompt of each (0 = A,
// 1 + k = B_k), and the count per prompt to split the result back with SplitStackedVelocity.
struct StackedRows {
  at::Tensor rows;                 // int64 [M].
  std::vector<int> prompt_of_row;  // [M].
  std::vector<int64_t> counts;     // [1 + len(rows_b)].
};
StackedRows StackPromptRows(const at::Tensor& rows_a, const std::vector<at::Tensor>& rows_b);
// v: [M, 60] the velocities of stacked.rows in order; a prompt without rows stays undefined.
VelocityBatch SplitStackedVelocity(const at::Tensor& v, const StackedRows& stacked);

// What the caller's forward kinematics makes of the final particles: one ParticleGeometry per row
// of `final_states_denormalised` ([N, 60], metres / radians).
using FinalGeometryFn = std::function<absl::StatusOr<std::vector<ParticleGeometry>>(
    const at::Tensor& final_states_denormalised)>;

// A stand-in for forward kinematics when none is available (tests, benchmarks, a hand-less
// deployment): clearance = min over occupied final contact slots of the distance to F, object
// distance = mean over occupied slots of the distance to O (+inf for both with no occupied slot).
// The trees must outlive the returned function.
FinalGeometryFn MakeContactProxyGeometryFn(const geometry::PointKdTree& forbidden,
                                           const geometry::PointKdTree& object);

// ---------------------------------------------------------------------------------------------
// The steps of Algorithm 1, each a function a reader can match to the paper.

// The generator used for every random draw of a request (libtorch's CPU mt19937).
at::Generator MakeSteeringGenerator(uint64_t seed);

// x * std + mean per dimension. [N, 60] → [N, 60].
at::Tensor DenormaliseStates(const at::Tensor& x, const StateCodec& codec);

// Eq. 2: x̂_c = x_c + (1 − t) v_c^A, with v^A the UNGUIDED prompt-A velocity. [N, 32] normalised.
at::Tensor LookaheadContacts(const at::Tensor& x, const at::Tensor& v_a, float t);

// d(x̂_c, S) per particle: the minimum over OCCUPIED slots of the Euclidean distance (m) from the
// de-normalised slot position to the nearest point of `set`. +inf with no occupied slot or an
// empty set, NaN when an occupied slot is not finite. contacts: [N, 32] normalised.
std::vector<float> ContactSetDistance(const at::Tensor& contacts, const StateCodec& codec,
                                      const geometry::PointKdTree& set);

// orth(g, a) = g − (⟨g, a⟩ / ⟨a, a⟩) a, row by row: the dot products are per particle, never over
// the batch (docs/reference.md, Steering). Rows with a = 0 return g. g, a: [N, D].
at::Tensor Orth(const at::Tensor& g, const at::Tensor& a);

// g_⊥ = orth(v_c^A − v_c^B, v_c^A) (Eq. 3). v_c_a, v_c_b: [M, 32].
at::Tensor PerpendicularGuidance(const at::Tensor& v_c_a, const at::Tensor& v_c_b);

// The gate of Eq. 3: indices k with d(x̂_c^(k), F) < gate_m, as an int64 1-D tensor.
at::Tensor GatedRows(const std::vector<float>& forbidden_distance_m, float gate_m);

// True when step i lies in the guidance window [window_lo, window_hi] and guidance is enabled.
bool InGuidanceWindow(const SteeringConfig& config, int step);

// Eq. 3 on the gated rows: returns v with v_c[rows] ← v_c^A[rows] + w g_⊥(v_c^A[rows], v_b_rows_c),
// every other entry (all of x_g, all ungated rows) unchanged. v_a: [N, 60]; v_b_rows: [M, 60]
// prompt-B velocities of `rows` in the same order; rows: int64 [M].
at::Tensor ApplyGatedGuidance(const at::Tensor& v_a, const at::Tensor& v_b_rows,
                              const at::Tensor& rows, float w);

// Eq. 3 summed over K forbidden parts (Perp-Neg with several negatives): v_c ← v_c^A +
// Σ_k w 1[k gates the row] orth(v_c^A − v_c^{B_k}, v_c^A), every orth taken against the UNGUIDED
// v_c^A, the terms added in the order k = 0..K−1. rows[k]: int64 [M_k], the rows part k's gate
// fired for; v_b_rows[k]: [M_k, 60] their prompt-B_k velocities. With K = 1 the result is
// ApplyGatedGuidance's, bit for bit.
at::Tensor ApplySummedGatedGuidance(const at::Tensor& v_a, const std::vector<at::Tensor>& v_b_rows,
                                    const std::vector<at::Tensor>& rows, float w);

// ψ(d; s) = clamp(d / s, 0, 1) (Eq. 4). +inf → 1, NaN → NaN.
float Psi(float distance_m, float saturation_m);

// Eq. 4: Φ = ½ ψ(d_F; τ) + ½ (1 − ψ(d_O; δ)) per particle, in [0, 1] (NaN if a distance is).
std::vector<float> Potential(const std::vector<float>& forbidden_distance_m,
                             const std::vector<float>& object_distance_m, float tau_m,
                             float delta_m);

// Eq. 5: ω_k ∝ exp(λ Φ_max^(k)), normalised to sum 1. Computed as exp(λ(Φ_max − max Φ_max)),
// which equals FK steering's clamp(exp(λΦ), 0, 1e10) after normalisation whenever its clamp is
// inactive (λ ≤ 23 for Φ ∈ [0, 1], so at the paper's λ = 20) and cannot overflow beyond it.
// Each unnormalised weight is clamped to [0, 1]; NaN Φ → weight 0; all zero → uniform.
std::vector<double> MaxPotentialWeights(const std::vector<float>& phi_max, float lambda);

// 1 / Σ ω_k² of normalised weights, in [1, N].
double EffectiveSampleSize(const std::vector<double>& weights);

// Draws N ancestors with replacement in proportion to `weights` by `scheme`
// (steering_config.h), sorted ascending. REQUIRES: weights non-negative with positive sum.
std::vector<int64_t> DrawAncestors(const std::vector<double>& weights, at::Generator& generator,
                                   ResamplingScheme scheme = ResamplingScheme::kMultinomial);

// The particle population that resampling permutes: x, v and Φ_max travel together.
struct ParticleSet {
  at::Tensor x;                // [N, 60]
  at::Tensor v;                // [N, 60] the (guided) velocity used by the following churn step
  std::vector<float> phi_max;  // [N]
};

// Resampling (Algorithm 1 line 13): draws ancestors from `weights` by `scheme` and replaces
// particle k by particle ancestors[k] in x, v and phi_max. Returns the ancestors.
absl::StatusOr<std::vector<int64_t>> Resample(const std::vector<double>& weights,
                                              ResamplingScheme scheme, at::Generator& generator,
                                              ParticleSet* particles);

// The deterministic Euler step of the flow ODE: x + v dt.
at::Tensor EulerStep(const at::Tensor& x, const at::Tensor& v, float dt);

// Eq. 6: x + (v − η ε̂) dt + sqrt(2η(1 − t) dt) ε with ε̂ = x − t v over the FULL state and
// ε ~ N(0, I) drawn from `generator` as randn({N, 60}). η = 0 returns EulerStep(x, v, dt) bit
// for bit and draws nothing.
at::Tensor ChurnStep(const at::Tensor& x, const at::Tensor& v, float t, float dt, float eta,
                     at::Generator& generator);

// Number of distinct particles among the rows of x: rows within `tolerance` of each other in
// every coordinate (normalised units) count once. Not bitwise equality: copies made by
// resampling come out of a batched forward a few ulps apart (BLAS treats rows at different
// positions of the batch differently), which is no diversity. [N, D] → in [1, N].
inline constexpr float kSameParticleTolerance = 1e-4f;
int CountUniqueParticles(const at::Tensor& x, float tolerance = kSameParticleTolerance);

// ---------------------------------------------------------------------------------------------
// The sampler.

struct ResamplingEvent {
  int step = 0;
  double ess = 0.0;                // effective sample size of `weights` (before resampling).
  std::vector<float> phi_max;      // Φ_max after this step's update, before resampling.
  std::vector<double> weights;     // normalised ω (Eq. 5).
  std::vector<int64_t> ancestors;  // new particle k is old particle ancestors[k].
  int unique_ancestors = 0;
};

// Wall-clock seconds per stage of one request.
struct StageTimings {
  double model_s = 0.0;        // inside VelocityField::Velocity.
  double guidance_s = 0.0;     // look-ahead, gate, orth, guided update.
  double distances_s = 0.0;    // k-d tree queries for d(x̂_c, F), d(x̂_c, O) and Φ.
  double resampling_s = 0.0;   // weights, draw, permutation.
  double integration_s = 0.0;  // Euler / churn updates and the unique-particle count.
  double selection_s = 0.0;    // de-normalisation, the caller's FinalGeometryFn, SelectBest.
  double total_s = 0.0;
};

struct SteeringDiagnostics {
  std::vector<int> unique_particles;  // [S] distinct particles after each step.
  // [S] fraction of particles gated (by any part's gate; 0 outside the window).
  std::vector<float> guidance_fire_rate;
  std::vector<std::vector<float>> phi;  // [S][N] Φ(x̂_c) of each step, before resampling.
  std::vector<std::vector<float>> forbidden_distance_m;  // [S][N] d(x̂_c, F), same order.
  std::vector<ResamplingEvent> resampling;               // one per executed resampling.
  std::vector<ParticleGeometry> final_geometry;          // [N] from the FinalGeometryFn.
  // [S] of [N, 32]: x̂_c of each step (Eq. 2) de-normalised (metres, occupancy), before
  // resampling; only with SamplerOptions::record_lookahead.
  std::vector<at::Tensor> lookahead_contacts;
  int model_calls = 0;
  int64_t model_rows_a = 0;  // particle-evaluations under prompt A over the request.
  int64_t model_rows_b = 0;  // under prompt B (every B_k's rows summed).
  StageTimings timings;
};

struct SteeringResult {
  at::Tensor states;               // [N, 60] final particles, normalised.
  at::Tensor states_denormalised;  // [N, 60] the same in metres / radians.
  std::vector<float> phi_max;      // [N] running max potential along each ancestry.
  int selected = 0;                // index of the chosen particle.
  Selection selection;             // how it was chosen.
  SteeringDiagnostics diagnostics;
};

struct SamplerOptions {
  // When the prompt-B pass runs. kGatedRowsOnly (docs/design.md, Sampler speed): a second
  // Velocity call with only the gated rows. kWithA: inside the window, one Velocity call with all
  // rows under both prompts (one forward of 2N rows instead of two smaller ones; identical results
  // for a row-independent field).
  enum class BPass { kGatedRowsOnly, kWithA };
  BPass b_pass = BPass::kGatedRowsOnly;
  // Called before every step with its index; a non-OK status (deadline, cancellation) aborts the
  // request with that status.
  std::function<absl::Status(int step)> before_step;
  // Keep every step's look-ahead contacts in SteeringDiagnostics::lookahead_contacts (a viewer
  // plays them). Off by default: S x N x 32 floats. Only reads: the result is the same bit for
  // bit with and without it.
  bool record_lookahead = false;
  // Several forbidden parts (Perp-Neg with several negatives): the region F_k of each negative
  // prompt B_k, in the field's order (the field evaluates rows_b[k] under B_k). Term k of Eq. 3
  // fires for the particles with d(x̂_c, F_k) < gate and runs prompt B_k on those rows only;
  // `forbidden` (F: the potential, the selection) should be their union. Empty (the default): one
  // negative prompt whose region is `forbidden` itself. The trees must outlive the call.
  std::vector<const geometry::PointKdTree*> negative_regions;
};

// Runs Algorithm 1. Validates `config` first (InvalidArgument naming the field). Φ_max is updated
// at the steps of R (Algorithm 1 line 12) whether or not resampling is enabled, so bon/cfg report
// the score they would have been resampled on; only enable_resampling moves particles.
// Errors from the field or the FinalGeometryFn are returned as they are; libtorch exceptions
// become Internal.
absl::StatusOr<SteeringResult> RunSteeredSampler(VelocityField& field, const SteeringConfig& config,
                                                 const StateCodec& codec,
                                                 const geometry::PointKdTree& forbidden,
                                                 const geometry::PointKdTree& object,
                                                 const FinalGeometryFn& final_geometry,
                                                 const SamplerOptions& options = {});

}  // namespace negrasp::steering
