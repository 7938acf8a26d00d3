#pragma once

// Random vectors drawn in a fixed order. C++ leaves the order in which the arguments of a call (and the
// operands of +) are evaluated unspecified: Eigen::Vector2d(noise(rng), noise(rng)) gets its first draw
// in y with GCC and in x with clang, so one seed gave two different scenes, depending on the compiler
// (found by the clang sanitizer build: a statistical test saw other samples). These draw the last
// coordinate first — the order GCC used, in which the recorded results (docs/, data/) were made.
#include <Eigen/Core>

namespace plucker {

template <typename Distribution, typename Engine>
Eigen::Vector2d DrawVector2(Distribution& distribution, Engine& engine) {
  const double y = distribution(engine);
  const double x = distribution(engine);
  return Eigen::Vector2d(x, y);
}

template <typename Distribution, typename Engine>
Eigen::Vector3d DrawVector3(Distribution& distribution, Engine& engine) {
  const double z = distribution(engine);
  const double y = distribution(engine);
  const double x = distribution(engine);
  return Eigen::Vector3d(x, y, z);
}

}  // namespace plucker
