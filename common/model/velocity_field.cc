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

absl::StatusOr<steering::VelocityBatch> DitVelocityField::Velocity(const at::Tensor& x, float t,
                                                                   const at::Tensor& rows_a,
                                                                   const at::Tensor& rows_b) {
  try {
    const int64_t na = rows_a.defined() ? rows_a.numel() : 0;
    const int64_t nb = rows_b.defined() ? rows_b.numel() : 0;
    steering::VelocityBatch out;
    if (na + nb == 0) return out;
    std::vector<torch::Tensor> parts;
    if (na > 0) parts.push_back(x.index_select(0, rows_a.to(torch::kLong)));
    if (nb > 0) parts.push_back(x.index_select(0, rows_b.to(torch::kLong)));
    auto stacked = parts.size() == 1 ? parts[0] : torch::cat(parts, 0);
    std::vector<int> prompt_of_row(na + nb, 0);
    std::fill(prompt_of_row.begin() + na, prompt_of_row.end(), 1);
    ASSIGN_OR_RETURN(VelocityOutput v, generator_.Velocity(stacked, t, *memory_, prompt_of_row));
    if (na > 0) out.a = v.velocity.narrow(0, 0, na);
    if (nb > 0) out.b = v.velocity.narrow(0, na, nb);
    rows_evaluated_ += na + nb;
    ++calls_;
    return out;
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
