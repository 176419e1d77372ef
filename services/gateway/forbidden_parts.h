#pragma once
// Which forbidden parts a grasp request avoids, and the region and prompt B of each
// (GraspRequest.forbidden_region). The parser may flag several parts ("... do not touch the
// handle or the spout"); the paper (Sec. 3.2) builds F and prompt B from one of them.
//
//   std::vector<std::string> unenforced;
//   std::vector<std::string> names = EnforcedForbiddenParts(parse, request.forbidden_region(),
//                                                           &unenforced);
//   ... ground with names as GroundRequest.forbidden ...
//   ASSIGN_OR_RETURN(std::vector<ForbiddenPart> parts,
//                    SplitForbiddenRegion(names, category, ground_request, ground, f_indices));
//   SetSamplerForbiddenParts(parts, f_indices, &sample_request);

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "negrasp/v1/gateway.pb.h"

namespace negrasp::gateway {

// One forbidden part the sampler is asked to avoid.
struct ForbiddenPart {
  std::string name;          // vocabulary name, e.g. "teapot_handle".
  std::string prompt_b;      // "Grasp the {category} by the {part}" (common/ontology PromptB).
  std::vector<int> indices;  // the points of F grounding labelled with `name`.
};

// The forbidden parts of `parse` to enforce: the first one the instruction names
// (parse.forbidden_part; the first flagged in vocabulary order when it names none) first, then,
// with UNION (or UNSPECIFIED), every other flagged part in vocabulary order. With FIRST_PART
// the others go to `unenforced` (vocabulary order) instead. Empty when nothing is forbidden.
std::vector<std::string> EnforcedForbiddenParts(const v1::ParseResponse& parse,
                                                v1::ForbiddenRegion region,
                                                std::vector<std::string>* unenforced);

// F split by part, in the order of `names`: part k gets the entries of `forbidden_indices` (F
// after the gateway dropped low-confidence parts) whose grounding label is names[k]. A part with
// no point left is omitted. One name takes all of F as it is. INTERNAL when several names must be
// told apart and grounding gave no label per point.
absl::StatusOr<std::vector<ForbiddenPart>> SplitForbiddenRegion(
    const std::vector<std::string>& names, const std::string& category,
    const v1::GroundRequest& ground_request, const v1::GroundResponse& ground,
    const std::vector<int>& forbidden_indices);

// The sampler's share: one part (or none) as prompt_b and forbidden_indices, exactly as
// before per-part guidance existed; several as SampleRequest.forbidden_parts, one prompt B and
// region each (their union is F).
void SetSamplerForbiddenParts(const std::vector<ForbiddenPart>& parts,
                              const std::vector<int>& forbidden_indices,
                              v1::SampleRequest* request);

}  // namespace negrasp::gateway
