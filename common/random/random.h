#pragma once
// A small, platform-independent random source for everything that must be reproducible from a
// seed: procedural objects, grasp synthesis, annealing.
//
// The standard library's distributions differ between implementations, so anything drawn through
// them would change across toolchains. Rng is SplitMix64 (Steele, Lea and Flood, "Fast splittable
// pseudorandom number generators", OOPSLA 2014) with our own uniform mapping, so the same seed
// gives the same numbers everywhere.
//
//   random::Rng rng(random::MixSeed(seed, category_index));
//   const double radius_m = rng.Uniform(0.036, 0.044);
//
// Not for cryptography, not thread-safe (one Rng per task).

#include <cstdint>
#include <string_view>

#include "common/text/text.h"

namespace negrasp::random {

// SplitMix64's increment: 2^64 divided by the golden ratio, rounded to odd.
inline constexpr uint64_t kSplitMixGamma = 0x9E3779B97F4A7C15ULL;
// The two multipliers of SplitMix64's output function.
inline constexpr uint64_t kSplitMixMul1 = 0xBF58476D1CE4E5B9ULL;
inline constexpr uint64_t kSplitMixMul2 = 0x94D049BB133111EBULL;

// SplitMix64's output function alone: a bijective scramble of `x`.
inline uint64_t SplitMixFinalize(uint64_t x) {
  x = (x ^ (x >> 30)) * kSplitMixMul1;
  x = (x ^ (x >> 27)) * kSplitMixMul2;
  return x ^ (x >> 31);
}

// One SplitMix64 step: a well-mixed 64-bit function of `x`.
inline uint64_t SplitMix64(uint64_t x) { return SplitMixFinalize(x + kSplitMixGamma); }

// Combines two values into one seed (order matters).
inline uint64_t MixSeed(uint64_t a, uint64_t b) {
  return SplitMix64(a ^ (SplitMix64(b) + 0x632BE59BD9B4E019ULL + (a << 6) + (a >> 2)));
}

// Standard FNV-1a (the published offset basis) of a string, for seeding from names.
inline uint64_t HashName(std::string_view name) {
  return text::Fnv1a(name, text::kFnv1aPublishedBasis);
}

class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}

  // The SplitMix64 sequence: SplitMix64 of the running state.
  uint64_t Next() {
    const uint64_t out = SplitMix64(state_);
    state_ += kSplitMixGamma;
    return out;
  }
  // Uniform in [0, 1) with 53 random bits.
  double Unit() { return static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0); }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
  // Uniform integer in [lo, hi] (inclusive).
  int UniformInt(int lo, int hi) {
    return lo + static_cast<int>(Next() % static_cast<uint64_t>(hi - lo + 1));
  }
  bool Bernoulli(double p) { return Unit() < p; }

 private:
  uint64_t state_;
};

}  // namespace negrasp::random
