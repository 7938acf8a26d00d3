#pragma once

// The one thread pool and the one thread-count rule of plucker. Every `num_threads` option in the
// library, the command line and Python means the same: > 0 that many threads, 0 (or less) one per
// hardware thread (ThreadCount). Work is handed out in blocks from an atomic counter, so uneven items
// balance themselves; what an item computes must depend on its index only (write results to slot i),
// which makes every outcome the same for any thread count. The calling thread is one of the workers.

#include <functional>

namespace plucker {

// num_threads > 0: num_threads; else std::thread::hardware_concurrency(), at least 1.
int ThreadCount(int num_threads);

// Runs fn(i) for i in [0, n) on ThreadCount(num_threads) threads (never more than n), each index exactly
// once. `progress(done, n)` (may be empty) is called from the calling thread only, after each 1 % of
// the items it sees done (at least one item), and once at the end.
void ParallelFor(int n, int num_threads, const std::function<void(int i)>& fn,
                 const std::function<void(int done, int total)>& progress = {});

// Calls body(begin, end, thread) over disjoint ranges covering [0, count) on `threads` threads (exactly;
// thread in [0, threads) names the worker, for per-thread scratch). An exception thrown by the body is
// rethrown in the caller after every worker has stopped.
void ParallelForRanges(long count, int threads, const std::function<void(long begin, long end, int thread)>& body);

}  // namespace plucker
