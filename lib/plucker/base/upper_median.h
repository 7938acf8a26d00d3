#pragma once

// The median that the robust scales and typical sizes of plucker take: the element at index n / 2 of
// the sorted values — for an even count the upper of the two middle ones, not their mean — found by
// partial sorting (linear time). The values are taken by copy, so the caller's order is kept.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace plucker {

// Precondition: `values` is not empty (every caller has a fallback of its own for none).
inline double UpperMedian(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace plucker
