#pragma once

// Seconds on the monotonic clock (std::chrono::steady_clock), for the stages' timings: only differences
// mean anything.
#include <chrono>

namespace plucker {

inline double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace plucker
