#pragma once
// State layout of the generator and the codec between the model's normalised space and metres.
//
// The flow model denoises x = (x_g ∈ R^28, x_c ∈ R^{8×4}) (paper Eq. 1), flattened here to 60
// floats per particle: x_g first (translation 3, axis-angle 3, 22 ShadowHand joints), then contact
// slot k at [28 + 4k, 28 + 4k + 4) = (x, y, z, occupancy). The model works in a normalised space
// whose per-dimension statistics are stored with the checkpoint (docs/design.md, Model);
// steering needs metres for distances, so a StateCodec maps between the two:
//
//   metres = normalised * std + mean,        normalised = (metres - mean) / std.
//
//   ASSIGN_OR_RETURN(StateCodec codec, StateCodec::Create(checkpoint.mean, checkpoint.std));
//   float z_m = codec.Denormalise(kContactOffset + 2, x_norm);
//
// A slot counts as occupied when its de-normalised occupancy exceeds kOccupiedThreshold.
// Not a model: it knows nothing about the network, only the 60 statistics pairs.
//
// Thread safety: immutable after construction; safe to share.

#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "common/hand/pose_layout.h"

namespace negrasp::steering {

inline constexpr int kGraspDim = hand::kPoseDim;  // x_g: translation 3 + axis-angle 3 + 22 joints.
inline constexpr int kNumContactSlots = 8;        // x_c: 8 slots (paper Eq. 1).
inline constexpr int kContactSlotDim = 4;         // xyz (m) + occupancy.
inline constexpr int kContactDim = kNumContactSlots * kContactSlotDim;  // 32.
inline constexpr int kContactOffset = kGraspDim;                        // x_c starts at 28.
inline constexpr int kStateDim = kGraspDim + kContactDim;               // 60.
// docs/design.md, Steering defaults: only slots with de-normalised occupancy > 0.5 count in
// d(x̂_c, ·).
inline constexpr float kOccupiedThreshold = 0.5f;

class StateCodec {
 public:
  // Identity statistics (mean 0, std 1): normalised space is already metres.
  StateCodec();
  StateCodec(const StateCodec&) = default;
  StateCodec& operator=(const StateCodec&) = default;

  // REQUIRES: 60 entries each, every mean finite, every std finite and > 0.
  // Returns InvalidArgument naming the offending index otherwise.
  static absl::StatusOr<StateCodec> Create(const std::vector<float>& mean,
                                           const std::vector<float>& std);

  const std::array<float, kStateDim>& mean() const { return mean_; }
  const std::array<float, kStateDim>& std() const { return std_; }
  bool is_identity() const { return is_identity_; }

  float Denormalise(int dim, float normalised) const { return normalised * std_[dim] + mean_[dim]; }
  float Normalise(int dim, float metres) const { return (metres - mean_[dim]) / std_[dim]; }

 private:
  std::array<float, kStateDim> mean_;
  std::array<float, kStateDim> std_;
  bool is_identity_ = true;
};

}  // namespace negrasp::steering
