#pragma once
// LruCache: a small thread-safe least-recently-used map, here for LLM parses keyed by
// (category, instruction) so a repeated instruction costs no model call.
//
//   LruCache<std::string, ParseResult> cache(1024);
//   cache.Put(key, result);
//   std::optional<ParseResult> hit = cache.Get(key);  // refreshes the entry
//
// Capacity 0 disables the cache (Get always misses).

#include <cstddef>
#include <list>
#include <optional>
#include <unordered_map>
#include <utility>

#include "absl/base/thread_annotations.h"
#include "absl/synchronization/mutex.h"

namespace negrasp::parser {

template <typename K, typename V>
class LruCache {
 public:
  explicit LruCache(size_t capacity) : capacity_(capacity) {}
  LruCache(const LruCache&) = delete;
  LruCache& operator=(const LruCache&) = delete;

  std::optional<V> Get(const K& key) {
    absl::MutexLock lock(&mu_);
    auto it = index_.find(key);
    if (it == index_.end()) return std::nullopt;
    order_.splice(order_.begin(), order_, it->second);
    return it->second->second;
  }

  void Put(const K& key, V value) {
    if (capacity_ == 0) return;
    absl::MutexLock lock(&mu_);
    auto it = index_.find(key);
    if (it != index_.end()) {
      it->second->second = std::move(value);
      order_.splice(order_.begin(), order_, it->second);
      return;
    }
    order_.emplace_front(key, std::move(value));
    index_[key] = order_.begin();
    if (order_.size() > capacity_) {
      index_.erase(order_.back().first);
      order_.pop_back();
    }
  }

  size_t size() {
    absl::MutexLock lock(&mu_);
    return order_.size();
  }

 private:
  const size_t capacity_;
  absl::Mutex mu_;
  std::list<std::pair<K, V>> order_ ABSL_GUARDED_BY(mu_);  // most recent first.
  std::unordered_map<K, typename std::list<std::pair<K, V>>::iterator> index_ ABSL_GUARDED_BY(mu_);
};

}  // namespace negrasp::parser
