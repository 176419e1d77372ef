#include "common/model/velocity_field.h"

#include <torch/torch.h>

#include "absl/strings/str_cat.h"
#include "common/status/status_macros.h"

namespace negrasp::model {

DitVelocityField::DitVelocityField(const GraspGenerator& generator,
                                   std::shared_ptr<const CachedMemory> memory)
    : generator_(generator), memory_(std::move(memory)) {}

absl::StatusOr<std::unique_ptr<DitVelocityField>> DitVelocityField::Create(
    const GraspGenerator& generator, const torch::Tensor& points, const std::string& prompt_a,
    const std::string& prompt_b) {
  ASSIGN_OR_RETURN(auto memory, generator.PrepareMemory(points, {prompt_a, prompt_b}));
  return std::make_unique<DitVelocityField>(generator, std::move(memory));
}

absl::StatusOr<steering::VelocityBatch> DitVelocityField::Velocity(
    const at::Tensor& x, float t, const at::Tensor& rows_a, const std::vector<at::Tensor>& rows_b) {
  try {
    const steering::StackedRows stacked = steering::StackPromptRows(rows_a, rows_b);
    if (stacked.prompt_of_row.empty()) return steering::SplitStackedVelocity({}, stacked);
    ASSIGN_OR_RETURN(VelocityOutput v, generator_.Velocity(x.index_select(0, stacked.rows), t,
                                                           *memory_, stacked.prompt_of_row));
    rows_evaluated_ += static_cast<int64_t>(stacked.prompt_of_row.size());
    ++calls_;
    return steering::SplitStackedVelocity(v.velocity, stacked);
  } catch (const c10::Error& e) {
    return absl::InternalError(absl::StrCat("DitVelocityField: ", e.what_without_backtrace()));
  }
}

absl::StatusOr<steering::StateCodec> MakeStateCodec(const GraspGenerator& generator) {
  const StateStats& s = generator.stats();
  return steering::StateCodec::Create(std::vector<float>(s.mean.begin(), s.mean.end()),
                                      std::vector<float>(s.std.begin(), s.std.end()));
}

}  // namespace negrasp::model
