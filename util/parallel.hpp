// util/parallel — the one parallel-for of the project. Items are claimed through an atomic
// counter and each item writes only its own output slot, so results never depend on the thread
// count or timing. The first exception a worker throws is re-thrown on the caller's thread (a
// throw inside std::thread would std::terminate); once one is caught no new item starts.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace uavplan::util {

/// Worker threads for `requested` (0 = the machine's hardware concurrency), never more than
/// there are items and at least one.
inline unsigned worker_count(unsigned requested, std::size_t items) {
  unsigned threads = requested == 0 ? std::max(1U, std::thread::hardware_concurrency()) : requested;
  return static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(items, 1)));
}

/// body(i) for every i in [0, count) on worker_count(threads, count) threads (the caller's
/// thread is one of them).
template <class F>
void parallel_for(std::size_t count, unsigned threads, F&& body) {
  threads = worker_count(threads, count);
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        body(i);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next.store(count);
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace uavplan::util
