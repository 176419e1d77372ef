#pragma once
// DitVelocityField: the steering's VelocityField (common/steering/steering.h) backed by a
// GraspGenerator and one request's CachedMemory, prompt 0 = A (positive rewrite) and 1 + k = B_k
// ("Grasp the {category} by the {part}", one per forbidden part; usually just B). Rows under A
// and under each B are stacked and evaluated in ONE batched forward; geometry and every
// prompt's keys/values were computed once by PrepareMemory.
//
//   ASSIGN_OR_RETURN(auto field, DitVelocityField::Create(*gen, points, prompt_a, prompt_b));
//   ASSIGN_OR_RETURN(steering::StateCodec codec, MakeStateCodec(*gen));
//   RunSteeredSampler(*field, config, codec, forbidden, object, fk_fn);
//
// Thread safety: one field per request; the generator may be shared by many fields.

#include <memory>
#include <string>

#include "common/model/grasp_generator.h"
#include "common/steering/state_codec.h"
#include "common/steering/steering.h"

namespace negrasp::model {

class DitVelocityField : public steering::VelocityField {
 public:
  // `generator` must outlive the field.
  DitVelocityField(const GraspGenerator& generator, std::shared_ptr<const CachedMemory> memory);
  static absl::StatusOr<std::unique_ptr<DitVelocityField>> Create(const GraspGenerator& generator,
                                                                  const torch::Tensor& points,
                                                                  const std::string& prompt_a,
                                                                  const std::string& prompt_b);

  // rows_b[k] runs under the memory's prompt 1 + k.
  absl::StatusOr<steering::VelocityBatch> Velocity(const at::Tensor& x, float t,
                                                   const at::Tensor& rows_a,
                                                   const std::vector<at::Tensor>& rows_b) override;

  int64_t rows_evaluated() const { return rows_evaluated_; }
  int calls() const { return calls_; }

 private:
  const GraspGenerator& generator_;
  std::shared_ptr<const CachedMemory> memory_;
  int64_t rows_evaluated_ = 0;
  int calls_ = 0;
};

// The steering's codec from the checkpoint's state statistics.
absl::StatusOr<steering::StateCodec> MakeStateCodec(const GraspGenerator& generator);

}  // namespace negrasp::model
