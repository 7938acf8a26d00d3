#include "plucker/base/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace plucker {

int ThreadCount(int num_threads) {
  return num_threads > 0 ? num_threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void ParallelFor(int n, int num_threads, const std::function<void(int i)>& fn,
                 const std::function<void(int done, int total)>& progress) {
  if (n <= 0) return;
  const int threads = std::min(ThreadCount(num_threads), n);
  // Blocks small enough to balance, large enough that the counter is not contended.
  const int block = std::clamp(n / (threads * 16), 1, 256);
  const int report_every = std::max(1, n / 100);
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  auto work = [&](bool report) {
    int reported = 0;
    for (int begin = next.fetch_add(block); begin < n; begin = next.fetch_add(block)) {
      const int end = std::min(n, begin + block);
      for (int i = begin; i < end; ++i) fn(i);
      const int total_done = done.fetch_add(end - begin) + (end - begin);
      if (report && progress && total_done - reported >= report_every && total_done < n) {
        progress(total_done, n);
        reported = total_done;
      }
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(threads - 1);
  for (int t = 1; t < threads; ++t) workers.emplace_back(work, false);
  work(true);
  for (std::thread& worker : workers) worker.join();
  if (progress) progress(n, n);
}

void ParallelForRanges(long count, int threads, const std::function<void(long begin, long end, int thread)>& body) {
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

}  // namespace plucker
