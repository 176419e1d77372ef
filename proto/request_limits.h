#pragma once
// The size limits of the public contract, in one place: the gateway checks them at the edge and
// each worker checks its own share again, so a worker called directly is just as strict. The
// .proto comments state the same numbers for clients.

namespace negrasp::v1 {

inline constexpr int kMaxObjectPoints = 20000;      // GraspRequest / SampleRequest points.
inline constexpr int kMaxInstructionChars = 1000;   // GraspRequest / ParseRequest instruction.
inline constexpr int kMaxPromptChars = 1000;        // SampleRequest prompt A and prompt B.
inline constexpr int kMaxCategoryChars = 64;        // object category names.

}  // namespace negrasp::v1
