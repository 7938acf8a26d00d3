#pragma once

// Constants shared by the core and the plugins: π, degree ↔ radian factors and ∞ (one definition, so
// that files compiled together in a unity build do not each define their own).
#include <limits>

namespace plucker {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace plucker
