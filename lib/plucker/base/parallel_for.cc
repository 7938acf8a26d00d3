#include "plucker/base/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace plucker {

int DefaultThreadCount() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

void ParallelFor(int n, int num_threads, const std::function<void(int i)>& fn,
                 const std::function<void(int done, int total)>& progress) {
  if (n <= 0) return;
  const int threads = std::min(num_threads > 0 ? num_threads : DefaultThreadCount(), n);
  // Blocks small enough to balance, large enough that the counter is not contended.
  const int block = std::clamp(n / (threads * 16), 1, 256);
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  auto work = [&](bool report) {
    int reported = 0;
    for (int begin = next.fetch_add(block); begin < n; begin = next.fetch_add(block)) {
      const int end = std::min(n, begin + block);
      for (int i = begin; i < end; ++i) fn(i);
      const int total_done = done.fetch_add(end - begin) + (end - begin);
      if (report && progress && total_done - reported >= 1024) {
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

}  // namespace plucker
