#pragma once

// Noise and perturbations applied to a model: noisy observations for the pipeline to triangulate from,
// and perturbed poses and structure for an adjustment to start from (model_simulation.h makes the
// exact models these apply to).

#include <cstdint>
#include <set>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace simulation {

// Adds Gaussian noise (sigma_px per coordinate) to every keypoint and segment endpoint of `model`.
void AddObservationNoise(double sigma_px, uint64_t seed, colmap::Reconstruction* model);

struct PerturbationOptions {
  double rotation_deg = 1.0;       // each pose rotated by this angle about a random axis
  double center_shift = 0.4;       // each camera centre moved by this distance in a random direction
  double point_sigma = 0.05;       // isotropic Gaussian per coordinate
  double line_rotation_deg = 1.0;  // each line rotated about its midpoint by this angle
  double line_shift = 0.05;        // and moved by this distance perpendicular to itself
  std::set<colmap::image_t> keep;  // images left unperturbed (e.g. the ones that fix the gauge)
  uint64_t seed = 2;
};

// Moves every pose (but those in `keep`), point and line by the amounts above; lines keep their
// segment endpoints in step (p1, p2 move with the line).
void PerturbReconstruction(const PerturbationOptions& options, colmap::Reconstruction* model);

}  // namespace simulation
}  // namespace plucker
