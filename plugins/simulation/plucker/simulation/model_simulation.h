#pragma once

// Synthetic scenes, the one generator behind `plucker simulate` / `demo`, the bundle-adjustment tests and
// the scale benchmarks.
//
// Scenes (world units; z up):
//   "planes" — two orthogonal walls (x = 0 and y = 0, 2 × 2) seen from a 70° arc 5 units in front of them,
//              as in Wu et al. (2015), Section 6; points and segments (0.3–1.2 long) on the walls.
//   "box"    — a 2 × 2 × 1.5 box: its 12 edges first, then segments and points on its sides and top, seen
//              from a full ring 5.5 units from its centre.
//   "volume" — points and segments (0.8–2 long) anywhere in the cube [−2, 2]³, seen from a ring of radius
//              8 at heights in ±1, each camera looking near the origin: the bundle-adjustment test scene.
// Cameras: any COLMAP model (`camera_model`); PINHOLE, SIMPLE_RADIAL (k = −0.05) and OPENCV (mild
// distortion) have documented defaults, the others DefaultCameraParams (synthetic_camera.h). Image size
// and focal length default to 1024 × 768 px, 900 px (planes, box) and 640 × 480 px, 500 px (volume).
// With `cameras` = N > 0 the images cycle through N cameras whose focal lengths differ by 2 % each.
// Poses are COLMAP's cam_from_world; pixels have COLMAP's origin (first pixel centre at (0.5, 0.5)).
//
// Visibility: a feature is observed in an image when it lies in front of the camera (depth > 0.1) and
// projects inside the image; a segment needs both endpoints inside and (planes, box) a projected length
// ≥ 20 px.
// With max_point_track / max_line_track = N > 0 only the N images nearest to the feature that see it keep
// their observation (as a real model's tracks are shorter than "every view"); with min_point_track > 0
// each point's cap is drawn from [min_point_track, max_point_track]. Features seen in fewer than
// two images are dropped. Ids start at 1 and are consecutive.

#include <cstdint>
#include <string>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace simulation {

struct SimulationOptions {
  std::string scene = "planes";
  int views = 8;
  int lines = 40;
  int points = 200;
  double noise_px = 0.5;           // Gaussian, per coordinate of every keypoint and segment endpoint
  double pose_noise_deg = 0.0;     // input poses: rotated by this angle about a random axis
  double pose_noise_frac = 0.0;    //   and their centres moved by 2 × this (the scene is ~2 across)
  double point_noise_frac = 0.02;  // input points: Gaussian, RMS 3D offset 2 × this
  std::string camera_model = "PINHOLE";
  int cameras = 0;  // 0: one camera per image
  int width = 0;    // 0: the scene's default (above)
  int height = 0;
  double focal = 0.0;
  int max_point_track = 0;  // 0: every image that sees the point
  // With max_point_track > 0: each point keeps a track length drawn uniformly from
  // [min_point_track, max_point_track] (0: exactly max_point_track), as in a real model.
  int min_point_track = 0;
  int max_line_track = 0;
  // Interior samples per segment (LineSegment2D::samples): the images of the 3D segment's points at
  // fractions 1/(n+1) … n/(n+1) along it, through the camera's distortion, with the endpoints' noise;
  // a sample outside the image is left out. 0–100 (--segment-samples; lines2D_samples.txt stores them).
  int segment_samples = 0;
  uint64_t seed = 1;
};

// The exact scene: poses, points and lines (true segment endpoints) with their tracks and noise-free
// observations; every point's and line's error is 0. False with a message naming the bad option
// (as its command-line flag, e.g. "--views").
bool SimulateScene(const SimulationOptions& options, colmap::Reconstruction* truth, std::string* error);

// SimulateScene, then noise_px of observation noise: the true poses and structure with noisy observations
// (what a bundle adjustment started nearby should return close to). Poses and structure are exact.
bool SimulateNoisyScene(const SimulationOptions& options, colmap::Reconstruction* model, std::string* error);

// A pair of model directories' contents for the pipeline:
//   reference — SimulateScene's exact model;
//   input     — the same images with noisy observations (noise_px), poses and points perturbed
//               (pose_noise_*, point_noise_frac), and line tracks carried only by the segments'
//               LINE3D_IDs (no lines3D rows: they are to be triangulated).
bool SimulateModels(const SimulationOptions& options, colmap::Reconstruction* input, colmap::Reconstruction* reference,
                    std::string* error);

}  // namespace simulation
}  // namespace plucker
