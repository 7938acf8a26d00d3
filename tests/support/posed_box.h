#pragma once

// The simulated scene the adjustment tests share: the `box` scene, 10 views, 0.5 px noise on every
// observation, the input poses off by 1° and 1 % of the scene (the README's demo perturbation).
#include <cstdint>

#include "plucker/simulation/model_simulation.h"

namespace plucker::testing {

inline simulation::SimulationOptions PosedBoxOptions(int points, int lines, uint64_t seed) {
  simulation::SimulationOptions options;
  options.scene = "box";
  options.views = 10;
  options.points = points;
  options.lines = lines;
  options.noise_px = 0.5;
  options.pose_noise_deg = 1.0;
  options.pose_noise_frac = 0.01;
  options.seed = seed;
  return options;
}

}  // namespace plucker::testing
