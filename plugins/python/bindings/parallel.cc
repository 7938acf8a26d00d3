#include "parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace plucker::python {

int RequestedThreads(int num_threads) {
  return num_threads > 0 ? num_threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

int ResolveThreads(int num_threads, long count, long min_items_per_thread) {
  long threads = RequestedThreads(num_threads);
  threads = std::min(threads, std::max(1L, count / std::max(1L, min_items_per_thread)));
  return static_cast<int>(std::max(1L, threads));
}

void ParallelFor(long count, int threads, const std::function<void(long begin, long end, int thread)>& body) {
  if (threads <= 1 || count <= 1) {
    if (count > 0) body(0, count, 0);
    return;
  }
  // Chunks small enough to balance, large enough that the counter is not contended.
  const long chunk = std::max(1L, std::min(256L, count / (8L * threads)));
  std::atomic<long> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](int thread) {
    try {
      for (long begin = next.fetch_add(chunk); begin < count; begin = next.fetch_add(chunk)) {
        body(begin, std::min(count, begin + chunk), thread);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(count);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace plucker::python
