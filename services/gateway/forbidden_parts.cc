#include "services/gateway/forbidden_parts.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "common/ontology/ontology.h"

namespace negrasp::gateway {

std::vector<std::string> EnforcedForbiddenParts(const v1::ParseResponse& parse,
                                                v1::ForbiddenRegion region,
                                                std::vector<std::string>* unenforced) {
  std::vector<std::string> flagged;
  for (const v1::PartEntry& part : parse.parts()) {
    if (part.forbidden()) flagged.push_back(part.name());
  }
  if (flagged.empty()) return {};
  // Prompt B has always named the first part the instruction names: that one leads.
  const auto first = std::find(flagged.begin(), flagged.end(), parse.forbidden_part());
  const std::string lead = first == flagged.end() ? flagged.front() : *first;
  std::vector<std::string> enforced = {lead};
  for (const std::string& name : flagged) {
    if (name == lead) continue;
    if (region == v1::FORBIDDEN_REGION_FIRST_PART) {
      unenforced->push_back(name);
    } else {
      enforced.push_back(name);
    }
  }
  return enforced;
}

absl::StatusOr<std::vector<ForbiddenPart>> SplitForbiddenRegion(
    const std::vector<std::string>& names, const std::string& category,
    const v1::GroundRequest& ground_request, const v1::GroundResponse& ground,
    const std::vector<int>& forbidden_indices) {
  std::vector<ForbiddenPart> parts;
  if (forbidden_indices.empty()) return parts;
  if (names.size() == 1) {
    parts.push_back({names[0], ontology::PromptB(category, names[0]), forbidden_indices});
    return parts;
  }
  const int n = ground_request.points().xyz_size() / 3;
  if (ground.labels_size() != n) {
    return absl::InternalError(absl::StrCat(
        "ground: ", ground.labels_size(), " labels for ", n,
        " points: the forbidden region cannot be split into its ", names.size(), " parts"));
  }
  for (const std::string& name : names) {
    const auto& vocabulary = ground_request.vocabulary();
    const int label = static_cast<int>(std::find(vocabulary.begin(), vocabulary.end(), name) -
                                       vocabulary.begin());
    ForbiddenPart part{name, ontology::PromptB(category, name), {}};
    for (int idx : forbidden_indices) {
      if (idx >= 0 && idx < n && ground.labels(idx) == label) part.indices.push_back(idx);
    }
    if (!part.indices.empty()) parts.push_back(std::move(part));
  }
  return parts;
}

void SetSamplerForbiddenParts(const std::vector<ForbiddenPart>& parts,
                              const std::vector<int>& forbidden_indices,
                              v1::SampleRequest* request) {
  request->clear_forbidden_parts();
  request->clear_forbidden_indices();
  request->clear_prompt_b();
  if (parts.size() > 1) {
    for (const ForbiddenPart& part : parts) {
      v1::ForbiddenPart* out = request->add_forbidden_parts();
      out->set_prompt_b(part.prompt_b);
      out->mutable_forbidden_indices()->Add(part.indices.begin(), part.indices.end());
    }
    return;
  }
  if (!parts.empty()) request->set_prompt_b(parts[0].prompt_b);
  request->mutable_forbidden_indices()->Add(forbidden_indices.begin(), forbidden_indices.end());
}

}  // namespace negrasp::gateway
