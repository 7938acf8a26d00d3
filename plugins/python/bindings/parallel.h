#pragma once

// The batch functions' threads: items [0, count) in chunks handed out from an atomic counter, so that
// tracks of uneven cost balance. Results must be written to per-item slots; the GIL must be released
// by the caller (nothing here touches Python).

#include <functional>

namespace plucker::python {

// The number of threads a `num_threads` argument asks for: 0 (or less) means one per hardware thread.
int RequestedThreads(int num_threads);

// The number of threads for a `num_threads` argument (RequestedThreads); at most one
// per `min_items_per_thread` items, at least one.
int ResolveThreads(int num_threads, long count, long min_items_per_thread = 64);

// Calls body(begin, end, thread_index) over disjoint ranges covering [0, count), on `threads` threads
// (the calling thread is one of them). An exception in a worker is rethrown in the caller.
void ParallelFor(long count, int threads, const std::function<void(long begin, long end, int thread)>& body);

}  // namespace plucker::python
