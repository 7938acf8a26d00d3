#pragma once

// A simulated model at its true geometry (true poses, points and lines) with noisy observations, so
// that every residual is the noise itself: what the residual-scale, observation-filter and
// automatic-loss tests measure against the noise model's own scale.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/simulation/model_simulation.h"

namespace plucker::testing {

// The `box` scene, 10 views, 400 points, 150 lines: the reference's geometry with the input's
// observations at `noise_px` (Gaussian per pixel coordinate).
inline colmap::Reconstruction TrueGeometryNoisyObservations(double noise_px) {
  simulation::SimulationOptions options;
  options.scene = "box";
  options.views = 10;
  options.points = 400;
  options.lines = 150;
  options.noise_px = noise_px;
  colmap::Reconstruction input, reference;
  std::string error;
  EXPECT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  for (auto& [id, image] : reference.images) {
    const colmap::Image& noisy = input.images.at(id);
    EXPECT_EQ(noisy.points2D.size(), image.points2D.size());
    for (size_t k = 0; k < image.points2D.size() && k < noisy.points2D.size(); ++k) {
      image.points2D[k].xy = noisy.points2D[k].xy;
    }
  }
  for (auto& [key, segment] : reference.segments2D) {
    segment.p1 = input.segments2D.at(key).p1;
    segment.p2 = input.segments2D.at(key).p2;
  }
  return reference;
}

// 1.4826 × the median of a 2D Gaussian error's length (Rayleigh: σ √(2 ln 2)): the robust scale of
// point residuals under noise σ, computed from the distribution, independently of the code.
inline double ExpectedPointScale(double sigma) { return 1.4826 * sigma * std::sqrt(2.0 * std::log(2.0)); }

}  // namespace plucker::testing
