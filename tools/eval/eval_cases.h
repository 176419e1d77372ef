#pragma once
// The NegGrasp test cases of a dataset and the per-case predictions of a method, as files, so
// that every table can be recomputed from saved predictions without regenerating (issue: NegGrasp
// evaluation). One JSON line per case in predictions/<method>.jsonl.

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/dataset/dataset.h"
#include "negrasp/v1/gateway.pb.h"

namespace negrasp::eval {

struct EvalCase {
  int id = 0;       // index into the dataset's neggrasp list
  int object = -1;  // index into Dataset::objects
  std::string category;
  std::string forbidden_part;
  int forbidden_label = -1;        // ground-truth part index of F
  std::vector<int> target_labels;  // T: parts the reference grasp touches, minus F
  std::string instruction;
  std::string cell() const { return category + "/" + forbidden_part; }
};

// The negated instructions of one split whose object and reference grasp are present: the test
// split for every reported figure, the training split for choosing settings without looking at
// the test split. `limit` > 0 keeps an even spread of at most that many (every k-th case).
std::vector<EvalCase> TestCases(const dataset::Dataset& data, int limit,
                                dataset::Split split = dataset::Split::kTest);

// The ids of `cases`, in their order.
std::vector<int> CaseIds(const std::vector<EvalCase>& cases);

// The request for a case: the object's points (no labels: grounding must work from language),
// and its mesh regenerated from the procedural generator when it matches the stored points.
absl::StatusOr<v1::ObjectModel> ObjectForCase(const dataset::Dataset& data, const EvalCase& c);

struct Prediction {
  int case_id = 0;
  int code = 0;  // gRPC code of the call
  std::string error;
  std::vector<float> pose;  // hand::kPoseDim
  bool no_region = false;
  std::string parsed_forbidden;
  int forbidden_points = 0;
  int stable = -1;  // physics: -1 not validated / unavailable
  double latency_s = 0;
  double sample_s = 0;
  std::vector<int> unique_particles;
  std::vector<float> firing_rate;
  // Physics: FCL penetration of the returned grasp into the mesh (m; -1 when not validated) and
  // the validations run (physics-checked selection may try several candidates).
  float physics_penetration_m = -1.f;
  int physics_tries = 0;
  double refine_s = 0;  // sampler's test-time refinement
  // The final particle population (scores::CaseScore's particle_viol and particle_spread_m; -1
  // when the response carried no particles, as predictions written before them).
  float particle_viol = -1.f;
  float particle_spread_m = -1.f;
  std::string model;  // the sampler's model identifier (a merge refuses shards of two models)
};

absl::Status WritePredictions(const std::string& path, const std::vector<Prediction>& rows);
absl::StatusOr<std::vector<Prediction>> ReadPredictions(const std::string& path);
Prediction FromResponse(int case_id, const v1::GraspResponse& response, int code,
                        const std::string& error, double latency_s);

}  // namespace negrasp::eval
