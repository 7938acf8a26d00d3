#pragma once

// The simulator's reference model with its default scene, noise free: what several pipeline tests
// align, evaluate and renumber.
#include <gtest/gtest.h>

#include <string>

#include "plucker/pipeline/model_simulation.h"

namespace plucker::testing {

inline colmap::Reconstruction SimulatedReference() {
  pipeline::SimulationOptions options;
  options.noise_px = 0.0;
  colmap::Reconstruction input, reference;
  std::string error;
  EXPECT_TRUE(pipeline::SimulateModels(options, &input, &reference, &error)) << error;
  return reference;
}

}  // namespace plucker::testing
