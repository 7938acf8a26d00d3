#pragma once

// The batch functions' threads: plucker's one pool and thread-count rule (plucker/base/parallel_for.h),
// with the batches' own floor of items per thread. Results must be written to per-item slots; the GIL
// must be released by the caller (nothing here touches Python).

#include "plucker/base/parallel_for.h"

namespace plucker::python {

// The number of threads a `num_threads` argument asks for: 0 (or less) means one per hardware thread.
inline int RequestedThreads(int num_threads) { return ThreadCount(num_threads); }

// The number of threads for a `num_threads` argument (RequestedThreads); at most one
// per `min_items_per_thread` items, at least one.
int ResolveThreads(int num_threads, long count, long min_items_per_thread = 64);

// body(begin, end, thread) over disjoint ranges covering [0, count) (ParallelForRanges).
inline void ParallelFor(long count, int threads, const std::function<void(long begin, long end, int thread)>& body) {
  ParallelForRanges(count, threads, body);
}

}  // namespace plucker::python
