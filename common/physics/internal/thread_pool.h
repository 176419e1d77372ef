#pragma once
// A small fixed-size thread pool for the physics worker: ParallelFor runs
// `fn(index, worker)` for every index in [0, count) on the pool's threads and
// returns when all are done. `worker` is the pool thread's number in [0,
// size()), so callers can keep one context per worker (ODE worlds are
// single-threaded objects). Several ParallelFor calls may run at once from
// different threads; their items share the queue.
//
// Each worker thread runs `on_thread_start` once before its first item and
// `on_thread_exit` when the pool shuts down (ODE's per-thread data allocation).
//
// What it is not: a general executor (no futures, no priorities, no work
// stealing).

#include <deque>
#include <functional>
#include <thread>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/synchronization/mutex.h"

namespace negrasp::physics::internal {

class ThreadPool {
 public:
  // REQUIRES: num_threads >= 1.
  ThreadPool(int num_threads, std::function<void()> on_thread_start = nullptr,
             std::function<void()> on_thread_exit = nullptr);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()); }

  // Runs fn(i, worker) for i in [0, count); blocks until all have returned. fn
  // must not throw.
  void ParallelFor(int count, const std::function<void(int index, int worker)>& fn);

 private:
  struct Batch;
  void WorkerLoop(int worker);

  std::function<void()> on_thread_start_;
  std::function<void()> on_thread_exit_;
  // Guards the queue, the stop flag and every queued Batch's next and done; a waiter in Await
  // wakes when a change under it makes its condition true.
  absl::Mutex mutex_;
  std::deque<Batch*> batches_ ABSL_GUARDED_BY(mutex_);
  bool stopping_ ABSL_GUARDED_BY(mutex_) = false;
  std::vector<std::thread> threads_;
};

}  // namespace negrasp::physics::internal
