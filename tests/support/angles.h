#pragma once

// π for the tests' degree ↔ radian conversions (one definition: test files share unity translation units).
namespace plucker::testing {

constexpr double kPi = 3.14159265358979323846;

}  // namespace plucker::testing
