#pragma once
// The ShadowHand grasp-vector and link layout (docs/reference.md, ShadowHand): the one home of
// the sizes every other layout is built from. shadow_hand.h documents them with the kinematic
// model and includes this header; the dataset, the model state, the proto converters and the
// physics validator refer to these names instead of repeating 28, 22 or 17.
//
//   std::array<float, hand::kPoseDim> pose;           // t (3, m), aa (3, rad), 22 joints (rad)
//   float* joints = pose.data() + hand::kJointOffset;
//
// Constants only, no Eigen or libtorch, so torch-free and Eigen-free headers can include it.

namespace negrasp::hand {

inline constexpr int kNumJoints = 22;
inline constexpr int kTranslationOffset = 0;                // 3 values, metres.
inline constexpr int kRotationOffset = 3;                   // 3 values, axis-angle, radians.
inline constexpr int kJointOffset = 6;                      // kNumJoints values, radians.
inline constexpr int kPoseDim = kJointOffset + kNumJoints;  // 28
static_assert(kPoseDim == 28, "DexGYS grasp vector: translation 3 + axis-angle 3 + 22 joints");

// Link-classification links; class kNumLinks (17) means "no link".
inline constexpr int kNumLinks = 17;
inline constexpr int kNoLink = kNumLinks;

}  // namespace negrasp::hand
