#pragma once
// The procedural objects' random source: common/random's SplitMix64, under the names the shape
// code uses.

#include "common/random/random.h"

namespace negrasp::objects::internal {

using random::HashName;
using random::MixSeed;
using random::Rng;
using random::SplitMix64;

}  // namespace negrasp::objects::internal
