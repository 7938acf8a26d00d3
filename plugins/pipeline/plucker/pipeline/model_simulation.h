#pragma once

#include <cstdint>
#include <string>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace pipeline {

// A synthetic scene as a pair of plucker model directories' contents:
//   reference — exact poses, points (with tracks), lines (Plücker line, true segment endpoints, tracks),
//               noise-free observations;
//   input     — the same images with noisy observations (Gaussian, `noise_px` per coordinate),
//               poses perturbed by `pose_noise_deg` / `pose_noise_frac`, points perturbed by
//               `point_noise_frac` (fractions of the scene size, ~2 units), and line tracks carried
//               only by the segments' LINE3D_IDs (no lines3D rows: they are to be triangulated).
// Scenes: "planes" — two orthogonal walls (x = 0 and y = 0) seen from a 70° arc in front of them, as in
// Wu et al. (2015), Section 6; "box" — the edges and faces of a 2×2×1.5 box seen from a full ring.
// Cameras: one per image, 1024×768, focal 900 px, any COLMAP model `camera_model` (PINHOLE,
// SIMPLE_RADIAL with k = −0.05 and OPENCV with mild distortion as documented defaults; the others with
// DefaultCameraParams of synthetic_camera.h). Observations that fall outside the
// image or behind the camera are dropped; features seen in fewer than two images are dropped.
struct SimulationOptions {
  std::string scene = "planes";
  int views = 8;
  int lines = 40;
  int points = 200;
  double noise_px = 0.5;
  double pose_noise_deg = 0.0;
  double pose_noise_frac = 0.0;
  double point_noise_frac = 0.02;
  std::string camera_model = "PINHOLE";
  uint64_t seed = 1;
};

// False with a message naming the bad option.
bool SimulateModels(const SimulationOptions& options, colmap::Reconstruction* input, colmap::Reconstruction* reference,
                    std::string* error);

}  // namespace pipeline
}  // namespace plucker
