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
  std::condition_variable finished;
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
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void ThreadPool::ParallelFor(int count, const std::function<void(int, int)>& fn) {
  if (count <= 0) return;
  Batch batch;
  batch.fn = &fn;
  batch.count = count;
  std::unique_lock<std::mutex> lock(mutex_);
  batches_.push_back(&batch);
  work_ready_.notify_all();
  batch.finished.wait(lock, [&] { return batch.done == batch.count; });
}

void ThreadPool::WorkerLoop(int worker) {
  if (on_thread_start_) on_thread_start_();
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    work_ready_.wait(lock, [&] { return stopping_ || !batches_.empty(); });
    if (batches_.empty()) break;  // stopping and nothing left
    Batch* batch = batches_.front();
    const int index = batch->next++;
    // The last item handed out retires the batch from the queue; it stays alive
    // until done.
    if (batch->next == batch->count) batches_.pop_front();
    lock.unlock();
    (*batch->fn)(index, worker);
    lock.lock();
    if (++batch->done == batch->count) batch->finished.notify_all();
  }
  lock.unlock();
  if (on_thread_exit_) on_thread_exit_();
}

}  // namespace negrasp::physics::internal
