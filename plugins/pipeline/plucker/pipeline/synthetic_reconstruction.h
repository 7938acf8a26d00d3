#pragma once

// Synthetic plucker models for tests and benchmarks: cameras on a ring looking at a box of points and
// segments, observations projected with a COLMAP camera model plus Gaussian pixel noise, and a
// perturbation of poses and structure to start an adjustment from.

#include <cstdint>
#include <set>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace pipeline {

struct SyntheticSceneOptions {
  int num_images = 12;
  int num_points = 300;
  int num_lines = 40;
  // Keep at most this many observations per point / line (the cameras nearest to it); 0 = all that see it.
  int max_point_track = 0;
  int max_line_track = 0;
  int camera_model_id = 1;  // PINHOLE
  int num_cameras = 1;      // images cycle through the cameras
  int width = 640;
  int height = 480;
  double focal = 500.0;
  double ring_radius = 8.0;     // camera centres, at heights in ±ring_height
  double ring_height = 1.0;
  double scene_half_size = 2.0;  // points and segments lie in [−h, h]³
  double sigma_px = 0.0;         // noise on keypoints and on each segment endpoint coordinate
  uint64_t seed = 1;
};

// Ground truth poses and structure; observations with noise. Points and lines seen by fewer than two
// images are dropped. Ids start at 1.
colmap::Reconstruction MakeSyntheticReconstruction(const SyntheticSceneOptions& options);

struct PerturbationOptions {
  double rotation_deg = 1.0;         // each pose rotated by this angle about a random axis
  double center_shift = 0.4;         // each camera centre moved by this distance in a random direction
  double point_sigma = 0.05;         // isotropic Gaussian per coordinate
  double line_rotation_deg = 1.0;    // each line rotated about its midpoint by this angle
  double line_shift = 0.05;          // and moved by this distance perpendicular to itself
  std::set<colmap::image_t> keep;    // images left unperturbed (e.g. the ones that fix the gauge)
  uint64_t seed = 2;
};

void PerturbReconstruction(const PerturbationOptions& options, colmap::Reconstruction* model);

}  // namespace pipeline
}  // namespace plucker
