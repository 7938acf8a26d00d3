#include "parallel.h"

#include <algorithm>

namespace plucker::python {

int ResolveThreads(int num_threads, long count, long min_items_per_thread) {
  long threads = RequestedThreads(num_threads);
  threads = std::min(threads, std::max(1L, count / std::max(1L, min_items_per_thread)));
  return static_cast<int>(std::max(1L, threads));
}

}  // namespace plucker::python
