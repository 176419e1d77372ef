#include "common/grounding/grounder.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/grounding/names.h"
#include "common/ontology/ontology.h"
#include "common/status/field_error.h"

namespace negrasp::grounding {
namespace {

absl::Status Invalid(const std::string& field, const std::string& what) {
  return status::InvalidField(field, what);
}

class LabelsGrounder final : public Grounder {
 public:
  std::string name() const override { return "labels"; }

  absl::StatusOr<GroundingResult> Ground(const GroundingInput& input) const override {
    if (!input.has_object_labels()) {
      return absl::FailedPreconditionError(
          "labels backend: the object carries no per-point part labels (object_point_labels)");
    }
    const std::string category = ResolveCategory(input.category, input.vocabulary);
    // Each of the object's own parts maps to one vocabulary entry: an exact normalised name
    // first, then the same ontology part or the same part words (with or without the noun).
    std::vector<int32_t> part_to_vocab(input.object_part_names.size(), -1);
    for (size_t j = 0; j < input.object_part_names.size(); ++j) {
      const std::string own = ontology::NormalizeName(input.object_part_names[j]);
      for (size_t v = 0; v < input.vocabulary.size() && part_to_vocab[j] < 0; ++v) {
        if (ontology::NormalizeName(input.vocabulary[v]) == own) part_to_vocab[j] = v;
      }
      for (size_t v = 0; v < input.vocabulary.size() && part_to_vocab[j] < 0; ++v) {
        if (SameName(input.object_part_names[j], input.vocabulary[v], category)) {
          part_to_vocab[j] = v;
        }
      }
    }
    GroundingResult result;
    result.backend = name();
    result.labels.resize(input.points.size());
    result.confidence.resize(input.points.size());
    for (size_t i = 0; i < input.points.size(); ++i) {
      const int32_t v = part_to_vocab[input.object_point_labels[i]];
      result.labels[i] = v;
      result.confidence[i] = v >= 0 ? 1.f : 0.f;
    }
    FillForbiddenRegion(input, &result);
    return result;
  }
};

}  // namespace

absl::Status ValidateInput(const GroundingInput& input) {
  if (input.points.empty()) return Invalid("points", "the cloud is empty");
  if (input.points.size() > static_cast<size_t>(kMaxPoints)) {
    return Invalid("points",
                   absl::StrCat(input.points.size(), " points exceed the limit of ", kMaxPoints));
  }
  for (size_t i = 0; i < input.points.size(); ++i) {
    if (!input.points[i].allFinite()) {
      return Invalid("points", absl::StrCat("point ", i, " has a non-finite coordinate"));
    }
  }
  if (input.vocabulary.empty()) return Invalid("vocabulary", "no candidate names given");
  if (input.vocabulary.size() > static_cast<size_t>(kMaxVocabulary)) {
    return Invalid("vocabulary", absl::StrCat(input.vocabulary.size(),
                                              " names exceed the limit of ", kMaxVocabulary));
  }
  for (size_t v = 0; v < input.vocabulary.size(); ++v) {
    const std::string field = absl::StrCat("vocabulary[", v, "]");
    if (input.vocabulary[v].empty()) return Invalid(field, "empty name");
    if (input.vocabulary[v].size() > static_cast<size_t>(kMaxNameChars)) {
      return Invalid(field, absl::StrCat("name of ", input.vocabulary[v].size(),
                                         " characters exceeds the limit of ", kMaxNameChars));
    }
  }
  for (size_t f = 0; f < input.forbidden.size(); ++f) {
    if (std::find(input.vocabulary.begin(), input.vocabulary.end(), input.forbidden[f]) ==
        input.vocabulary.end()) {
      return Invalid(absl::StrCat("forbidden[", f, "]"),
                     absl::StrCat("'", input.forbidden[f].substr(0, kMaxNameChars),
                                  "' is not in the vocabulary"));
    }
  }
  if (input.has_object_labels()) {
    if (input.object_point_labels.size() != input.points.size()) {
      return Invalid("object_point_labels",
                     absl::StrCat(input.object_point_labels.size(), " labels for ",
                                  input.points.size(), " points"));
    }
    if (input.object_part_names.empty()) {
      return Invalid("object_part_names", "labels given without part names");
    }
    if (input.object_part_names.size() > static_cast<size_t>(kMaxVocabulary)) {
      return Invalid("object_part_names",
                     absl::StrCat(input.object_part_names.size(), " names exceed the limit of ",
                                  kMaxVocabulary));
    }
    for (size_t i = 0; i < input.object_point_labels.size(); ++i) {
      const int32_t l = input.object_point_labels[i];
      if (l < 0 || l >= static_cast<int32_t>(input.object_part_names.size())) {
        return Invalid("object_point_labels",
                       absl::StrCat("label ", l, " of point ", i, " is outside [0, ",
                                    input.object_part_names.size(), ")"));
      }
    }
  }
  return absl::OkStatus();
}

void FillForbiddenRegion(const GroundingInput& input, GroundingResult* result) {
  std::vector<bool> flagged(input.vocabulary.size(), false);
  for (const std::string& f : input.forbidden) {
    for (size_t v = 0; v < input.vocabulary.size(); ++v) {
      if (input.vocabulary[v] == f) flagged[v] = true;
    }
  }
  result->forbidden_indices.clear();
  for (size_t i = 0; i < result->labels.size(); ++i) {
    const int32_t l = result->labels[i];
    if (l >= 0 && l < static_cast<int32_t>(flagged.size()) && flagged[l]) {
      result->forbidden_indices.push_back(static_cast<int32_t>(i));
    }
  }
  result->empty_reason = result->forbidden_indices.empty() ? kEmptyRegionReason : "";
}

std::unique_ptr<Grounder> MakeLabelsGrounder() { return std::make_unique<LabelsGrounder>(); }

GrounderSet::GrounderSet(std::string default_backend)
    : default_backend_(std::move(default_backend)) {}

void GrounderSet::Add(std::unique_ptr<Grounder> grounder) {
  grounders_.push_back(std::move(grounder));
}

void GrounderSet::MarkUnavailable(const std::string& name, const std::string& reason) {
  unavailable_.emplace_back(name, reason);
}

bool GrounderSet::Has(const std::string& name) const {
  for (const auto& g : grounders_) {
    if (g->name() == name) return true;
  }
  return false;
}

std::vector<std::string> GrounderSet::Available() const {
  std::vector<std::string> out;
  for (const auto& g : grounders_) out.push_back(g->name());
  return out;
}

std::vector<std::string> GrounderSet::Unavailable() const {
  std::vector<std::string> out;
  for (const auto& [name, reason] : unavailable_) out.push_back(name + ": " + reason);
  return out;
}

absl::StatusOr<const Grounder*> GrounderSet::Select(const GroundingInput& input,
                                                    const std::string& requested) const {
  std::string name = requested;
  if (name.empty()) name = input.has_object_labels() ? "labels" : default_backend_;
  for (const auto& g : grounders_) {
    if (g->name() == name) return g.get();
  }
  for (const auto& [unavailable, reason] : unavailable_) {
    if (unavailable == name) {
      return absl::FailedPreconditionError(
          absl::StrCat("backend '", name, "' is unavailable on this server: ", reason));
    }
  }
  if (name == "learned" || name == "labels" || name == "torchscript") {
    return absl::FailedPreconditionError(absl::StrCat(
        "backend '", name,
        "' is not configured on this server (available: ", absl::StrJoin(Available(), ", "), ")"));
  }
  return Invalid("backend", absl::StrCat("unknown backend '", name.substr(0, kMaxNameChars),
                                         "' (learned, labels, torchscript)"));
}

absl::StatusOr<GroundingResult> GrounderSet::Ground(const GroundingInput& input,
                                                    const std::string& requested) const {
  if (auto s = ValidateInput(input); !s.ok()) return s;
  absl::StatusOr<const Grounder*> grounder = Select(input, requested);
  if (!grounder.ok()) return grounder.status();
  return (*grounder)->Ground(input);
}

}  // namespace negrasp::grounding
