#pragma once
// The human summary `negrasp-cli grasp` prints by default: what the parser made of the
// instruction, the size of the forbidden region F, the chosen grasp's distances and contact
// links, the physics verdict per gravity direction, and where the time went. `--json` prints
// the full GraspResponse instead; this is for a person reading a terminal, not for parsing.
//
//   std::cout << cli::GraspSummary(response);
//
// Distances come in metres from the response and are printed in millimetres.

#include <string>

#include "negrasp/v1/gateway.pb.h"

namespace negrasp::cli {

// Several lines, each ending in '\n'. Fields the response leaves empty (no physics run, a
// skipped stage) are said so, not omitted; only the request line needs a request id.
std::string GraspSummary(const v1::GraspResponse& response);

}  // namespace negrasp::cli
