#pragma once

// The simulator's reference model with its default scene, noise free: what several pipeline tests
// align, evaluate and renumber.
#include <gtest/gtest.h>

#include <string>

#include "plucker/simulation/model_simulation.h"

namespace plucker::testing {

inline colmap::Reconstruction SimulatedReference() {
  simulation::SimulationOptions options;
  options.noise_px = 0.0;
  colmap::Reconstruction input, reference;
  std::string error;
  EXPECT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  return reference;
}

}  // namespace plucker::testing
