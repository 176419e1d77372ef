#pragma once
// VelocityBatcher: cross-request dynamic batching of the DiT's velocity evaluations, in the
// manner of Triton's dynamic batcher. Each request's sampling loop submits one job per step
// (its particles under prompt A, and under B where the gate fired); one worker thread takes the
// queued jobs of up to `max_batch_rows` rows, waiting at most `max_queue_delay` for more, and runs
// them as ONE forward pass over a memory made of every job's prompts (each job's rows keep their
// own flow time t). A job whose request was cancelled or whose deadline passed while queued is
// dropped before it reaches the model, and counted.
//
//   VelocityBatcher batcher(generator, {.max_batch_rows = 512, .max_queue_delay_us = 2000});
//   BatchedField field(&batcher, memory, deadline);   // a steering::VelocityField
//
// Thread safety: Submit may be called from any number of threads.

#include <torch/types.h>

#include <deque>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "common/model/grasp_generator.h"
#include "common/steering/steering.h"

namespace prometheus {
class Registry;
template <typename T>
class Family;
class Gauge;
class Histogram;
class Counter;
}  // namespace prometheus

namespace negrasp::sampler {

struct BatcherOptions {
  // false: every job runs alone, in the caller's thread (no queue, no worker thread). On a CPU
  // with few cores this is the faster setting: requests run side by side on the cores.
  bool enabled = true;
  int max_batch_rows = 512;       // rows of one forward pass.
  int max_queue_delay_us = 2000;  // how long the first job waits for company.
  int max_queued_jobs = 256;      // beyond: RESOURCE_EXHAUSTED at once.
};

class VelocityBatcher {
 public:
  VelocityBatcher(const model::GraspGenerator& generator, BatcherOptions options,
                  prometheus::Registry* registry);
  ~VelocityBatcher();
  VelocityBatcher(const VelocityBatcher&) = delete;
  VelocityBatcher& operator=(const VelocityBatcher&) = delete;

  // v_θ(x_k, t; prompt_of_row[k]) for every row, blocking until the batch that carries it ran.
  // `cancelled` is polled while queued (deadline passed or caller cancelled).
  absl::StatusOr<at::Tensor> Submit(std::shared_ptr<const model::CachedMemory> memory, at::Tensor x,
                                    float t, std::vector<int> prompt_of_row,
                                    std::function<bool()> cancelled);

  int queue_depth() const;

 private:
  struct Job;
  void WorkerLoop();
  void RunBatch(std::vector<std::shared_ptr<Job>>& jobs);
  absl::StatusOr<at::Tensor> Forward(const at::Tensor& x, const std::vector<float>& t_of_row,
                                     const model::CachedMemory& memory,
                                     const std::vector<int>& prompt_of_row);

  const model::GraspGenerator& generator_;
  BatcherOptions options_;
  // The worker waits on mu_ with Await: a change made under mu_ that makes its condition true
  // wakes it, so no separate condition variable is signalled.
  mutable absl::Mutex mu_;
  std::deque<std::shared_ptr<Job>> queue_ ABSL_GUARDED_BY(mu_);
  bool stop_ ABSL_GUARDED_BY(mu_) = false;
  std::thread worker_;
  prometheus::Gauge* queue_depth_gauge_ = nullptr;
  prometheus::Histogram* batch_rows_ = nullptr;
  prometheus::Histogram* batch_jobs_ = nullptr;
  prometheus::Counter* dropped_ = nullptr;
};

// The steering's VelocityField for one request, evaluated through the batcher: rows under A and
// under each negative prompt B_k (memory prompt 1 + k) are submitted as one job.
class BatchedField : public steering::VelocityField {
 public:
  BatchedField(VelocityBatcher* batcher, std::shared_ptr<const model::CachedMemory> memory,
               std::function<bool()> cancelled)
      : batcher_(batcher), memory_(std::move(memory)), cancelled_(std::move(cancelled)) {}

  absl::StatusOr<steering::VelocityBatch> Velocity(const at::Tensor& x, float t,
                                                   const at::Tensor& rows_a,
                                                   const std::vector<at::Tensor>& rows_b) override;

  double model_seconds() const { return model_seconds_; }

 private:
  VelocityBatcher* batcher_;
  std::shared_ptr<const model::CachedMemory> memory_;
  std::function<bool()> cancelled_;
  double model_seconds_ = 0;
};

}  // namespace negrasp::sampler
