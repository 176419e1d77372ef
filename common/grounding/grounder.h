#pragma once
// Grounder: labels every point of an object cloud with one name from a closed vocabulary given
// in the call, and returns the forbidden region F = the points that received a flagged name
// (paper Sec. 3.2, Find3D's role: "Find3D scores only the closed set of candidates given in a
// single call", so the caller hands over the full parsed vocabulary, not the forbidden part
// alone).
//
// Backends behind this one interface, built by factories:
//   * "learned"     (default): per-point features of the frozen part-aware point encoder of the
//                   shipped checkpoint (PartField's role) against an embedding of each name,
//                   cosine similarity times a learned temperature, arg-max over the call's
//                   candidates, softmax confidence (learned_grounder.h).
//   * "labels":     the object carries its own per-point part labels and names (OakInk
//                   objects): names are matched to the vocabulary by normalised name and
//                   ontology synonyms, no model; exact on labelled input.
//   * "torchscript": a configured TorchScript module mapping points [P, 3] and name
//                   embeddings [K, E] to scores [P, K] (an exported Find3D).
//
//   GroundingInput in{points, {"mug_body", "mug_handle"}, {"mug_handle"}, "mug"};
//   RETURN_IF_ERROR(ValidateInput(in));
//   ASSIGN_OR_RETURN(GroundingResult r, grounder->Ground(in));   // r.forbidden_indices = F
//
// Not the gRPC service (services/grounding) and not the parser (which makes the vocabulary).
// Thread safety: Ground() is const and may be called concurrently on every backend.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace negrasp::grounding {

// Request limits (proto/negrasp/v1/grounding.proto); beyond them INVALID_ARGUMENT naming the field.
inline constexpr int kMaxVocabulary = 64;
inline constexpr int kMaxNameChars = 64;
inline constexpr int kMaxPoints = 100000;

// Reason given when no point receives a forbidden name (proto GroundResponse.empty_reason).
inline constexpr char kEmptyRegionReason[] = "no point received a forbidden name";

struct GroundingInput {
  std::vector<Eigen::Vector3f> points;  // metres, object frame.
  std::vector<std::string> vocabulary;  // the closed candidate set of this call.
  std::vector<std::string> forbidden;   // each in vocabulary.
  std::string category;                 // may be empty.
  // Optional, the object's own labels: per point an index into object_part_names.
  std::vector<int32_t> object_point_labels;
  std::vector<std::string> object_part_names;

  bool has_object_labels() const { return !object_point_labels.empty(); }
};

struct GroundingResult {
  // Per point: index into vocabulary. The labels backend answers -1 for a point whose own part
  // matches no vocabulary name (it never guesses).
  std::vector<int32_t> labels;
  std::vector<float> confidence;           // per point, in [0, 1].
  std::vector<int32_t> forbidden_indices;  // ascending: the region F.
  std::string backend;                     // which backend answered.
  std::string empty_reason;                // kEmptyRegionReason when F is empty.
};

// INVALID_ARGUMENT naming the offending field ("points", "vocabulary", "vocabulary[3]",
// "forbidden[0]", "object_point_labels", "object_part_names") for: no points or more than
// kMaxPoints, a non-finite coordinate, an empty vocabulary or more than kMaxVocabulary names, an
// empty or over-long (> kMaxNameChars) name, a forbidden name outside the
// vocabulary, or object labels of the wrong length or out of range.
absl::Status ValidateInput(const GroundingInput& input);

// Sets forbidden_indices (points whose label is a forbidden name) and empty_reason from labels.
void FillForbiddenRegion(const GroundingInput& input, GroundingResult* result);

class Grounder {
 public:
  virtual ~Grounder() = default;
  // "learned", "labels" or "torchscript".
  virtual std::string name() const = 0;
  // REQUIRES: ValidateInput(input).ok(). Fills labels, confidence, F and backend.
  virtual absl::StatusOr<GroundingResult> Ground(const GroundingInput& input) const = 0;
};

// The model-free backend. FAILED_PRECONDITION from Ground() when the input carries no labels.
std::unique_ptr<Grounder> MakeLabelsGrounder();

// The backends one server holds and the rule that picks one per call: `requested` ("" = server
// default) names a backend; "" picks "labels" when the input carries labels, else the default
// backend. A backend that failed to load stays listed as unavailable with its reason, and a call
// naming it gets FAILED_PRECONDITION with that reason; an unknown name is INVALID_ARGUMENT
// ("backend").
class GrounderSet {
 public:
  explicit GrounderSet(std::string default_backend = "learned");
  void Add(std::unique_ptr<Grounder> grounder);
  void MarkUnavailable(const std::string& name, const std::string& reason);

  // Validates, selects, grounds.
  absl::StatusOr<GroundingResult> Ground(const GroundingInput& input,
                                         const std::string& requested) const;
  absl::StatusOr<const Grounder*> Select(const GroundingInput& input,
                                         const std::string& requested) const;
  bool Has(const std::string& name) const;
  std::vector<std::string> Available() const;
  // "name: reason" per unavailable backend.
  std::vector<std::string> Unavailable() const;

 private:
  std::string default_backend_;
  std::vector<std::unique_ptr<Grounder>> grounders_;
  std::vector<std::pair<std::string, std::string>> unavailable_;
};

}  // namespace negrasp::grounding
