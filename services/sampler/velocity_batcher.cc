#include "services/sampler/velocity_batcher.h"

#include <prometheus/counter.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>
#include <torch/torch.h>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "common/model/modules.h"

namespace negrasp::sampler {

struct VelocityBatcher::Job {
  std::shared_ptr<const model::CachedMemory> memory;
  at::Tensor x;
  float t = 0;
  std::vector<int> prompt_of_row;
  std::function<bool()> cancelled;
  // Filled by the worker; Submit's thread waits on mu until done.
  absl::Mutex mu;
  bool done ABSL_GUARDED_BY(mu) = false;
  absl::StatusOr<at::Tensor> result ABSL_GUARDED_BY(mu) = absl::UnknownError("not run");
};

VelocityBatcher::VelocityBatcher(const model::GraspGenerator& generator, BatcherOptions options,
                                 prometheus::Registry* registry)
    : generator_(generator), options_(options) {
  if (registry != nullptr) {
    queue_depth_gauge_ = &prometheus::BuildGauge()
                              .Name("negrasp_sampler_queue_depth")
                              .Help("Velocity jobs waiting for the batcher")
                              .Register(*registry)
                              .Add({});
    batch_rows_ = &prometheus::BuildHistogram()
                       .Name("negrasp_sampler_batch_size")
                       .Help("Rows (particle evaluations) per forward pass")
                       .Register(*registry)
                       .Add({}, prometheus::Histogram::BucketBoundaries{1, 2, 4, 8, 16, 32, 64, 128,
                                                                        256, 512, 1024});
    batch_jobs_ =
        &prometheus::BuildHistogram()
             .Name("negrasp_sampler_batch_requests")
             .Help("Concurrent requests merged into one forward pass")
             .Register(*registry)
             .Add({}, prometheus::Histogram::BucketBoundaries{1, 2, 3, 4, 6, 8, 12, 16, 32});
    dropped_ = &prometheus::BuildCounter()
                    .Name("negrasp_sampler_dropped_jobs_total")
                    .Help("Queued jobs dropped before the model because their call was over")
                    .Register(*registry)
                    .Add({});
  }
  // Without batching every request runs its own forwards in its own thread (no worker): the
  // requests in flight then use every core instead of queueing behind one thread.
  if (options_.enabled) worker_ = std::thread([this] { WorkerLoop(); });
}

VelocityBatcher::~VelocityBatcher() {
  {
    absl::MutexLock lock(&mu_);
    stop_ = true;
  }
  if (worker_.joinable()) worker_.join();
}

int VelocityBatcher::queue_depth() const {
  absl::MutexLock lock(&mu_);
  return static_cast<int>(queue_.size());
}

absl::StatusOr<at::Tensor> VelocityBatcher::Submit(
    std::shared_ptr<const model::CachedMemory> memory, at::Tensor x, float t,
    std::vector<int> prompt_of_row, std::function<bool()> cancelled) {
  if (!options_.enabled) {
    if (cancelled && cancelled()) {
      if (dropped_) dropped_->Increment();
      return absl::CancelledError("sampler: call ended before the forward");
    }
    if (batch_rows_) batch_rows_->Observe(static_cast<double>(prompt_of_row.size()));
    if (batch_jobs_) batch_jobs_->Observe(1);
    auto v = generator_.Velocity(x, t, *memory, prompt_of_row);
    if (!v.ok()) return v.status();
    return v->velocity;
  }
  auto job = std::make_shared<Job>();
  job->memory = std::move(memory);
  job->x = std::move(x);
  job->t = t;
  job->prompt_of_row = std::move(prompt_of_row);
  job->cancelled = std::move(cancelled);
  {
    absl::MutexLock lock(&mu_);
    if (static_cast<int>(queue_.size()) >= options_.max_queued_jobs) {
      return absl::ResourceExhaustedError(absl::StrCat("sampler: batcher queue full (",
                                                       queue_.size(), " jobs, limit ",
                                                       options_.max_queued_jobs, ")"));
    }
    queue_.push_back(job);
    if (queue_depth_gauge_) queue_depth_gauge_->Set(static_cast<double>(queue_.size()));
  }
  absl::MutexLock lock(&job->mu);
  job->mu.Await(absl::Condition(&job->done));
  return job->result;
}

void VelocityBatcher::WorkerLoop() {
  for (;;) {
    std::vector<std::shared_ptr<Job>> batch;
    {
      absl::MutexLock lock(&mu_);
      const auto has_work = [this]() ABSL_SHARED_LOCKS_REQUIRED(mu_) {
        return stop_ || !queue_.empty();
      };
      mu_.Await(absl::Condition(&has_work));
      if (stop_ && queue_.empty()) return;
      if (options_.enabled && options_.max_queue_delay_us > 0) {
        // Give concurrent requests a moment to join; stop waiting once the batch is full.
        const auto batch_full = [this]() ABSL_SHARED_LOCKS_REQUIRED(mu_) {
          int64_t rows = 0;
          for (const auto& j : queue_) rows += j->x.size(0);
          return stop_ || rows >= options_.max_batch_rows;
        };
        mu_.AwaitWithTimeout(absl::Condition(&batch_full),
                             absl::Microseconds(options_.max_queue_delay_us));
      }
      int64_t rows = 0;
      while (!queue_.empty()) {
        const int64_t next = queue_.front()->x.size(0);
        if (!batch.empty() && (!options_.enabled || rows + next > options_.max_batch_rows)) break;
        rows += next;
        batch.push_back(std::move(queue_.front()));
        queue_.pop_front();
      }
      if (queue_depth_gauge_) queue_depth_gauge_->Set(static_cast<double>(queue_.size()));
    }
    RunBatch(batch);
  }
}

absl::StatusOr<at::Tensor> VelocityBatcher::Forward(const at::Tensor& x,
                                                    const std::vector<float>& t_of_row,
                                                    const model::CachedMemory& memory,
                                                    const std::vector<int>& prompt_of_row) {
  // One forward for every row of every job, each row at its own request's flow time.
  auto v = generator_.VelocityPerRowTime(x, t_of_row, memory, prompt_of_row);
  if (!v.ok()) return v.status();
  return v->velocity;
}

void VelocityBatcher::RunBatch(std::vector<std::shared_ptr<Job>>& jobs) {
  // Drop jobs whose call is already over: they must not use the model.
  std::vector<std::shared_ptr<Job>> live;
  for (auto& job : jobs) {
    if (job->cancelled && job->cancelled()) {
      if (dropped_) dropped_->Increment();
      absl::MutexLock lock(&job->mu);
      job->result = absl::CancelledError("sampler: call ended while queued");
      job->done = true;
    } else {
      live.push_back(job);
    }
  }
  if (live.empty()) return;

  // One memory made of every job's prompts; each job's prompt ids are offset into it, and each
  // row keeps its own job's flow time.
  model::CachedMemory merged;
  std::vector<at::Tensor> xs;
  std::vector<int> prompts;
  std::vector<float> times;
  for (const auto& job : live) {
    const int offset = static_cast<int>(merged.prompts.size());
    merged.prompts.insert(merged.prompts.end(), job->memory->prompts.begin(),
                          job->memory->prompts.end());
    xs.push_back(job->x);
    for (int p : job->prompt_of_row) prompts.push_back(p + offset);
    times.insert(times.end(), job->prompt_of_row.size(), job->t);
  }
  absl::StatusOr<at::Tensor> out = Forward(torch::cat(xs, 0), times, merged, prompts);
  if (batch_rows_) batch_rows_->Observe(static_cast<double>(prompts.size()));
  if (batch_jobs_) batch_jobs_->Observe(static_cast<double>(live.size()));
  int64_t offset = 0;
  for (auto& job : live) {
    const int64_t n = job->x.size(0);
    absl::MutexLock lock(&job->mu);
    if (out.ok()) {
      job->result = out->narrow(0, offset, n).contiguous();
    } else {
      job->result = out.status();
    }
    offset += n;
    job->done = true;
  }
}

absl::StatusOr<steering::VelocityBatch> BatchedField::Velocity(
    const at::Tensor& x, float t, const at::Tensor& rows_a, const std::vector<at::Tensor>& rows_b) {
  const absl::Time start = absl::Now();
  steering::StackedRows stacked = steering::StackPromptRows(rows_a, rows_b);
  if (stacked.prompt_of_row.empty()) return steering::SplitStackedVelocity({}, stacked);
  absl::StatusOr<at::Tensor> v = batcher_->Submit(memory_, x.index_select(0, stacked.rows), t,
                                                  stacked.prompt_of_row, cancelled_);
  model_seconds_ += absl::ToDoubleSeconds(absl::Now() - start);
  if (!v.ok()) return v.status();
  return steering::SplitStackedVelocity(*v, stacked);
}

}  // namespace negrasp::sampler
