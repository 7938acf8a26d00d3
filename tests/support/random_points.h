#pragma once

// A random 3D point, each coordinate uniform in [−spread, spread]: the geometry tests' scatter.
#include <Eigen/Core>
#include <random>

namespace plucker::testing {

inline Eigen::Vector3d RandomPoint(std::mt19937_64* rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
}

}  // namespace plucker::testing
