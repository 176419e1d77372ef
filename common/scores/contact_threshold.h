#pragma once
// τ_v of the paper (Metrics appendix): 4 mm for every contact test. In a header of its own so
// that constants elsewhere (the squeeze reach in common/physics/protocol.h) can be tied to it
// without pulling in the scoring library and Eigen.

namespace negrasp::scores {

inline constexpr float kContactThresholdM = 0.004f;

}  // namespace negrasp::scores
