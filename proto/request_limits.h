#pragma once
// The size limits of the public contract, in one place: the gateway checks them at the edge and
// each worker checks its own share again, so a worker called directly is just as strict. The
// .proto comments state the same numbers for clients.

namespace negrasp::v1 {

inline constexpr int kMaxObjectPoints = 20000;     // GraspRequest / SampleRequest points.
inline constexpr int kMaxInstructionChars = 1000;  // GraspRequest / ParseRequest instruction.
inline constexpr int kMaxPromptChars = 1000;       // SampleRequest prompt A and prompt B.
inline constexpr int kMaxCategoryChars = 64;       // object category names.
// SampleRequest.forbidden_parts: one prompt B (encoded once per request) each.
inline constexpr int kMaxForbiddenParts = 16;
// Points the gateway samples from a mesh sent without points; a client that samples a labelled
// mesh itself (so its labels travel with the points) takes the same number.
inline constexpr int kMeshSamplePoints = 2048;

// Object geometry (metres, the object frame of common.proto: centred on its bounding box).
// The largest side of the bounding box must lie in [kMinObjectExtent_m, kMaxObjectExtent_m]: a
// ShadowHand (palm 98 mm long, distal capsules 7 mm in radius; docs/reference.md "ShadowHand")
// cannot hold less than about a centimetre or span more than about a metre. Checked at the
// gateway, where a mesh in millimetres or centimetres is caught and named.
inline constexpr double kMinObjectExtent_m = 0.01;
inline constexpr double kMaxObjectExtent_m = 1.0;
// Every coordinate of an object point or vertex satisfies |v| <= this (ten times the largest
// object): beyond it the object is not in the object frame, and float arithmetic on squared
// distances could overflow. Checked by the gateway, the sampler and physics.
inline constexpr double kMaxObjectCoordinate_m = 10.0;

// The opt-in look-ahead trajectories (GraspRequest.return_lookahead,
// SampleRequest.record_lookahead) hold, per particle and step, 8 contact slots x (x, y, z,
// occupancy), the potential and d(x̂_c, F). N x S x that must stay within kMaxLookaheadValues:
// 1 MiB packed, about 3 MB as proto3 JSON (N 16 x S 25 is 13600; N 256 allows S up to 30).
inline constexpr int kLookaheadValuesPerParticleStep = 8 * 4 + 2;
inline constexpr int kMaxLookaheadValues = 1 << 18;
inline constexpr long long LookaheadValues(int num_particles, int num_steps) {
  return static_cast<long long>(num_particles) * num_steps * kLookaheadValuesPerParticleStep;
}

}  // namespace negrasp::v1
