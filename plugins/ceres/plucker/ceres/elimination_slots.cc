#include "plucker/ceres/elimination_slots.h"

#include <algorithm>
#include <numeric>

namespace plucker {

std::vector<size_t> EliminationSlots(const std::vector<uint32_t>& key, int threads, size_t first_chunk) {
  const size_t n = key.size();
  std::vector<size_t> slot(n);
  std::iota(slot.begin(), slot.end(), size_t{0});
  if (threads <= 1 || n < 2) return slot;
  std::vector<size_t> order = slot;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
  const size_t t = static_cast<size_t>(threads);
  size_t next = 0;
  for (size_t item = 0; item < t; ++item) {
    // The first slot s ≥ 0 with (first_chunk + s) mod t == item.
    const size_t first = (item + t - first_chunk % t) % t;
    for (size_t s = first; s < n; s += t) slot[order[next++]] = s;
  }
  return slot;
}

}  // namespace plucker
