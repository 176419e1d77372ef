#include "common/refine/refine_config.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/status/field_error.h"

namespace negrasp::refine {

absl::Status ValidateRefineConfig(const RefineConfig& c) {
  if (c.steps < 1 || c.steps > kMaxSteps) {
    return status::InvalidField("refine.steps",
                                absl::StrCat("must be in [1, ", kMaxSteps, "], got ", c.steps));
  }
  if (c.top_k < 1 || c.top_k > kMaxTopK) {
    return status::InvalidField("refine.top_k",
                                absl::StrCat("must be in [1, ", kMaxTopK, "], got ", c.top_k));
  }
  if (!std::isfinite(c.penetration_tolerance_m) || c.penetration_tolerance_m <= 0.f ||
      c.penetration_tolerance_m > kMaxPenetrationTolerance_m) {
    return status::InvalidField("refine.penetration_tolerance_m",
                                absl::StrCat("must be in (0, ", kMaxPenetrationTolerance_m,
                                             "] m, got ", c.penetration_tolerance_m));
  }
  return absl::OkStatus();
}

absl::Status ValidateAnnealConfig(const AnnealConfig& c) {
  if (c.steps < 1 || c.steps > kMaxAnnealSteps) {
    return absl::InvalidArgumentError(
        absl::StrCat("anneal.steps: must be in [1, ", kMaxAnnealSteps, "], got ", c.steps));
  }
  return absl::OkStatus();
}

}  // namespace negrasp::refine
