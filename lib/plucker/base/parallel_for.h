#pragma once

// ParallelFor: runs fn(i) for i in [0, n) on `num_threads` threads (0: the machine's cores), each index
// exactly once. Indices are handed out in blocks by an atomic counter, so the work balances itself; what
// fn(i) computes must depend on i only (write results to slot i), which makes the outcome the same for
// any thread count. `progress(done, n)` (may be empty) is called only from the calling thread, now and
// then, and once at the end.

#include <functional>

namespace plucker {

int DefaultThreadCount();  // std::thread::hardware_concurrency(), at least 1

void ParallelFor(int n, int num_threads, const std::function<void(int i)>& fn,
                 const std::function<void(int done, int total)>& progress = {});

}  // namespace plucker
