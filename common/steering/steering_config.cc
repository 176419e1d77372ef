#include "common/steering/steering_config.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace negrasp::steering {

namespace {

// Debian's Abseil has its own absl::string_view, which std::string_view does not convert to.
absl::string_view Sv(std::string_view s) { return absl::string_view(s.data(), s.size()); }

absl::Status FieldError(std::string_view field, std::string_view requirement,
                        const std::string& got) {
  return absl::InvalidArgumentError(
      absl::StrCat("SteeringConfig.", Sv(field), " must be ", Sv(requirement), ", got ", got));
}

absl::Status CheckFiniteNonNegative(std::string_view field, float value) {
  if (!std::isfinite(value) || value < 0.f) {
    return FieldError(field, "finite and >= 0", absl::StrCat(value));
  }
  return absl::OkStatus();
}

absl::Status CheckFinitePositive(std::string_view field, float value) {
  if (!std::isfinite(value) || !(value > 0.f)) {
    return FieldError(field, "finite and > 0", absl::StrCat(value));
  }
  return absl::OkStatus();
}

}  // namespace

std::string_view SteeringModeName(SteeringMode mode) {
  switch (mode) {
    case SteeringMode::kSingle:
      return "single";
    case SteeringMode::kBestOfN:
      return "bon";
    case SteeringMode::kCfg:
      return "cfg";
    case SteeringMode::kSmc:
      return "smc";
    case SteeringMode::kFull:
      return "full";
  }
  return "unknown";
}

absl::StatusOr<SteeringMode> ParseSteeringMode(std::string_view name) {
  for (SteeringMode mode : {SteeringMode::kSingle, SteeringMode::kBestOfN, SteeringMode::kCfg,
                            SteeringMode::kSmc, SteeringMode::kFull}) {
    if (name == SteeringModeName(mode)) return mode;
  }
  return absl::InvalidArgumentError(absl::StrCat(
      "steering mode must be one of single, bon, cfg, smc, full; got \"", Sv(name), "\""));
}

std::string_view ResamplingSchemeName(ResamplingScheme scheme) {
  switch (scheme) {
    case ResamplingScheme::kMultinomial:
      return "multinomial";
    case ResamplingScheme::kSystematic:
      return "systematic";
  }
  return "unknown";
}

SteeringConfig ConfigForMode(SteeringMode mode, SteeringConfig base) {
  switch (mode) {
    case SteeringMode::kSingle:
      base.num_particles = 1;
      base.enable_guidance = false;
      base.enable_resampling = false;
      base.churn_eta = 0.f;
      break;
    case SteeringMode::kBestOfN:
      base.enable_guidance = false;
      base.enable_resampling = false;
      base.churn_eta = 0.f;
      break;
    case SteeringMode::kCfg:
      base.enable_guidance = true;
      base.enable_resampling = false;
      base.churn_eta = 0.f;
      break;
    case SteeringMode::kSmc:
      base.enable_guidance = true;
      base.enable_resampling = true;
      base.churn_eta = 0.f;
      break;
    case SteeringMode::kFull:
      base.enable_guidance = true;
      base.enable_resampling = true;
      break;
  }
  return base;
}

absl::Status ValidateSteeringConfig(const SteeringConfig& c) {
  if (c.num_particles < 1 || c.num_particles > kMaxParticles) {
    return FieldError("num_particles", absl::StrCat("in [1, ", kMaxParticles, "]"),
                      absl::StrCat(c.num_particles));
  }
  if (c.num_steps < 1 || c.num_steps > kMaxSteps) {
    return FieldError("num_steps", absl::StrCat("in [1, ", kMaxSteps, "]"),
                      absl::StrCat(c.num_steps));
  }
  const int last_step = c.num_steps - 1;
  if (auto s = CheckFiniteNonNegative("guidance_weight", c.guidance_weight); !s.ok()) return s;
  if (c.guidance_weight > kMaxGuidanceWeight) {
    return FieldError("guidance_weight", absl::StrCat("at most ", kMaxGuidanceWeight),
                      absl::StrCat(c.guidance_weight));
  }
  if (auto s = CheckFiniteNonNegative("gate_m", c.gate_m); !s.ok()) return s;
  if (c.window_lo < 0 || c.window_lo > last_step) {
    return FieldError("window_lo", absl::StrCat("in [0, num_steps - 1 = ", last_step, "]"),
                      absl::StrCat(c.window_lo));
  }
  if (c.window_hi < c.window_lo || c.window_hi > last_step) {
    return FieldError(
        "window_hi",
        absl::StrCat("in [window_lo = ", c.window_lo, ", num_steps - 1 = ", last_step, "]"),
        absl::StrCat(c.window_hi));
  }
  for (size_t j = 0; j < c.resample_steps.size(); ++j) {
    const int step = c.resample_steps[j];
    if (step < 0 || step > last_step) {
      return FieldError(absl::StrCat("resample_steps[", j, "]"),
                        absl::StrCat("in [0, num_steps - 1 = ", last_step, "]"),
                        absl::StrCat(step));
    }
    if (j > 0 && step <= c.resample_steps[j - 1]) {
      return FieldError(absl::StrCat("resample_steps[", j, "]"),
                        absl::StrCat("strictly greater than resample_steps[", j - 1,
                                     "] = ", c.resample_steps[j - 1]),
                        absl::StrCat(step));
    }
  }
  if (auto s = CheckFiniteNonNegative("lambda", c.lambda); !s.ok()) return s;
  if (auto s = CheckFinitePositive("tau_m", c.tau_m); !s.ok()) return s;
  if (auto s = CheckFinitePositive("delta_m", c.delta_m); !s.ok()) return s;
  if (!std::isfinite(c.churn_eta) || c.churn_eta < 0.f || c.churn_eta > kMaxChurnEta) {
    return FieldError("churn_eta", absl::StrCat("finite and in [0, ", kMaxChurnEta, "]"),
                      absl::StrCat(c.churn_eta));
  }
  if (auto s = CheckFiniteNonNegative("margin_m", c.margin_m); !s.ok()) return s;
  if (c.margin_relaxations < 0 || c.margin_relaxations > kMaxMarginRelaxations) {
    return FieldError("margin_relaxations", absl::StrCat("in [0, ", kMaxMarginRelaxations, "]"),
                      absl::StrCat(c.margin_relaxations));
  }
  return absl::OkStatus();
}

std::string DebugString(const SteeringConfig& c) {
  return absl::StrCat(
      "N=", c.num_particles, " S=", c.num_steps, " guidance=", c.enable_guidance ? "on" : "off",
      " w=", c.guidance_weight, " gate=", c.gate_m, "m window=[", c.window_lo, ",", c.window_hi,
      "]", " resampling=", c.enable_resampling ? "on" : "off", " R={",
      absl::StrJoin(c.resample_steps, ","), "} ", Sv(ResamplingSchemeName(c.resampling)),
      " lambda=", c.lambda, " tau=", c.tau_m, "m delta=", c.delta_m, "m eta=", c.churn_eta,
      " margin=", c.margin_m, "m relax=", c.margin_relaxations, " seed=", c.seed);
}

}  // namespace negrasp::steering
