#pragma once
// The names of the 17 link-classification links in their order (docs/reference.md, ShadowHand,
// "Links"), the one copy shadow_hand.cc (LinkName, LinkFromName) and the dataset's LinkNames()
// read. Kept out of pose_layout.h so that adding a name rebuilds only those two.

#include <array>

#include "common/hand/pose_layout.h"

namespace negrasp::hand {

inline constexpr std::array<const char*, kNumLinks> kLinkNames = {
    "palm",     "ffproximal", "ffmiddle",   "ffdistal", "mfproximal",   "mfmiddle",
    "mfdistal", "rfproximal", "rfmiddle",   "rfdistal", "lfmetacarpal", "lfproximal",
    "lfmiddle", "lfdistal",   "thproximal", "thmiddle", "thdistal"};
// The name of kNoLink.
inline constexpr const char* kNoLinkName = "none";

}  // namespace negrasp::hand
