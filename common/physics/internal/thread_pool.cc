#include "common/physics/internal/thread_pool.h"

#include <utility>

namespace negrasp::physics::internal {

// One ParallelFor call: items are handed out in order; the caller waits for
// `done == count`.
struct ThreadPool::Batch {
  const std::function<void(int, int)>* fn = nullptr;
  int count = 0;
  int next = 0;  // next index to hand out, guarded by the pool mutex
  int done = 0;  // finished items, guarded by the pool mutex
};

ThreadPool::ThreadPool(int num_threads, std::function<void()> on_thread_start,
                       std::function<void()> on_thread_exit)
    : on_thread_start_(std::move(on_thread_start)), on_thread_exit_(std::move(on_thread_exit)) {
  if (num_threads < 1) num_threads = 1;
  threads_.reserve(num_threads);
  for (int w = 0; w < num_threads; ++w) threads_.emplace_back([this, w] { WorkerLoop(w); });
}

ThreadPool::~ThreadPool() {
  {
    absl::MutexLock lock(&mutex_);
    stopping_ = true;
  }
  for (std::thread& t : threads_) t.join();
}

void ThreadPool::ParallelFor(int count, const std::function<void(int, int)>& fn) {
  if (count <= 0) return;
  Batch batch;
  batch.fn = &fn;
  batch.count = count;
  absl::MutexLock lock(&mutex_);
  batches_.push_back(&batch);
  mutex_.Await(absl::Condition(
      +[](Batch* b) { return b->done == b->count; }, &batch));
}

void ThreadPool::WorkerLoop(int worker) {
  if (on_thread_start_) on_thread_start_();
  const auto work_or_stop = [this]() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_) {
    return stopping_ || !batches_.empty();
  };
  mutex_.Lock();
  while (true) {
    mutex_.Await(absl::Condition(&work_or_stop));
    if (batches_.empty()) break;  // stopping and nothing left
    Batch* batch = batches_.front();
    const int index = batch->next++;
    // The last item handed out retires the batch from the queue; it stays alive
    // until done.
    if (batch->next == batch->count) batches_.pop_front();
    mutex_.Unlock();
    (*batch->fn)(index, worker);
    mutex_.Lock();
    ++batch->done;
  }
  mutex_.Unlock();
  if (on_thread_exit_) on_thread_exit_();
}

}  // namespace negrasp::physics::internal
