#pragma once
// SteeringConfig: every knob of Algorithm 1 (paper Sec. 3.3-3.4) with the paper's defaults, the
// ablation modes, and validation.
//
// The modes of the ablation (paper Table 2) and the unsteered baseline run through ONE sampler;
// a mode only sets knobs:
//
//   mode     particles  guidance  resampling  churn η
//   single   1          off       off         0
//   bon      N          off       off         0       (best-of-N: selection only)
//   cfg      N          on        off         0
//   smc      N          on        on          0       (deterministic SMC)
//   full     N          on        on          η       (the paper's method)
//
//   SteeringConfig config = ConfigForMode(SteeringMode::kSmc);
//   config.seed = request.seed();
//   RETURN_IF_ERROR(ValidateSteeringConfig(config));
//
// Not the sampler: RunSteeredSampler in steering.h reads these knobs. This header carries no
// libtorch so services can include it cheaply.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace negrasp::steering {

// Explicit limits on request size (a request beyond them is InvalidArgument, not slow).
inline constexpr int kMaxParticles = 256;
inline constexpr int kMaxSteps = 200;
// η beyond this distorts the marginal badly at S = 25 (paper Appendix: the equivalence check
// already fails from η = 0.3); the bound only rejects nonsense.
inline constexpr float kMaxChurnEta = 10.f;
inline constexpr int kMaxMarginRelaxations = 16;
// The paper sweeps w up to 8 (Table 3); a weight 1,000 times the default scales the guidance
// velocity past anything the flow's steps can integrate (FLT_MAX overflowed to a NaN pose). The
// bound only rejects nonsense.
inline constexpr float kMaxGuidanceWeight = 4000.f;

// The final selection's margin m from F (the one default; requests and sweeps override it). The
// paper leaves m unspecified; 10 mm is a "clearly clear" hand-surface clearance, 2.5x the 4 mm
// violation threshold τ_v of the metrics (docs/reference.md, "The paper"), so a selected
// compliant grasp still passes the metric with room for FK and point-sampling error (F's points
// lie about 4 mm apart on the small dataset's 2,048-point clouds).
inline constexpr float kDefaultSelectionMargin_m = 0.01f;

enum class SteeringMode { kSingle, kBestOfN, kCfg, kSmc, kFull };

// How resampling draws N ancestors "with replacement in proportion to ω" (Eq. 5). Both are
// unbiased: each particle's expected number of copies is N ω_k. Multinomial draws N independent
// ancestors; systematic draws one uniform offset u and takes the ancestors at (i + u) / N of the
// cumulative weights, so a particle gets ⌊N ω_k⌋ or ⌈N ω_k⌉ copies and flat weights keep every
// particle (docs/reference.md, "Resampling schemes").
enum class ResamplingScheme { kMultinomial, kSystematic };

// "multinomial", "systematic".
std::string_view ResamplingSchemeName(ResamplingScheme scheme);

// "single", "bon", "cfg", "smc", "full".
std::string_view SteeringModeName(SteeringMode mode);
// Inverse of SteeringModeName (case-sensitive); InvalidArgument naming the value otherwise.
absl::StatusOr<SteeringMode> ParseSteeringMode(std::string_view name);

struct SteeringConfig {
  // Defaults are the paper's final configuration (Sec. 4.2 "Implementation Details" and the
  // hyperparameter appendix): N 16, S 25, w 4, gate 50 mm, window [0, 24], R {10, 20}, λ 20,
  // η 0.1, τ 20 mm, δ 30 mm.
  int num_particles = 16;  // N.
  int num_steps = 25;      // S; dt = 1/S.

  // Gated perpendicular guidance (Eq. 3).
  bool enable_guidance = true;
  float guidance_weight = 4.f;  // w.
  float gate_m = 0.05f;         // fires when d(x̂_c, F) < gate_m.
  int window_lo = 0;            // guidance may fire at steps i ∈ [window_lo, window_hi].
  int window_hi = 24;

  // Max-potential SMC (Eq. 4-5).
  bool enable_resampling = true;
  std::vector<int> resample_steps = {10, 20};  // R, strictly increasing step indices.
  float lambda = 20.f;                         // weight sharpness λ.
  ResamplingScheme resampling = ResamplingScheme::kMultinomial;
  float tau_m = 0.02f;    // saturation distance τ for F.
  float delta_m = 0.03f;  // saturation distance δ for O.

  // Churn (Eq. 6); 0 is the deterministic Euler ODE, bit for bit.
  float churn_eta = 0.1f;

  // Final selection (final_selection.h): the margin m and the relaxation ladder m, m/2, ...,
  // m/2^margin_relaxations with τ_v inserted, then 0, then the least-violating candidate.
  float margin_m = kDefaultSelectionMargin_m;
  int margin_relaxations = 3;

  // Seeds the CPU torch::Generator of the initial noise, churn noise and resampling.
  uint64_t seed = 0;
};

// Paper defaults with the knobs of `mode` applied on top of `base` (see the table above). Only
// num_particles (single), enable_guidance, enable_resampling and churn_eta are touched.
SteeringConfig ConfigForMode(SteeringMode mode, SteeringConfig base = SteeringConfig());

// OK, or InvalidArgument whose message starts with "SteeringConfig.<field>" and states the
// allowed range and the offending value.
absl::Status ValidateSteeringConfig(const SteeringConfig& config);

// One line for logs: "N=16 S=25 w=4 gate=0.05m window=[0,24] R={10,20} λ=20 η=0.1 ...".
std::string DebugString(const SteeringConfig& config);

}  // namespace negrasp::steering
