#include "common/steering/state_codec.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace negrasp::steering {

StateCodec::StateCodec() {
  mean_.fill(0.f);
  std_.fill(1.f);
}

absl::StatusOr<StateCodec> StateCodec::Create(const std::vector<float>& mean,
                                              const std::vector<float>& std) {
  if (mean.size() != kStateDim) {
    return absl::InvalidArgumentError(
        absl::StrCat("StateCodec.mean must have ", kStateDim, " entries, got ", mean.size()));
  }
  if (std.size() != kStateDim) {
    return absl::InvalidArgumentError(
        absl::StrCat("StateCodec.std must have ", kStateDim, " entries, got ", std.size()));
  }
  StateCodec codec;
  codec.is_identity_ = true;
  for (int i = 0; i < kStateDim; ++i) {
    if (!std::isfinite(mean[i])) {
      return absl::InvalidArgumentError(
          absl::StrCat("StateCodec.mean[", i, "] must be finite, got ", mean[i]));
    }
    if (!std::isfinite(std[i]) || !(std[i] > 0.f)) {
      return absl::InvalidArgumentError(
          absl::StrCat("StateCodec.std[", i, "] must be finite and > 0, got ", std[i]));
    }
    codec.mean_[i] = mean[i];
    codec.std_[i] = std[i];
    if (mean[i] != 0.f || std[i] != 1.f) codec.is_identity_ = false;
  }
  return codec;
}

}  // namespace negrasp::steering
