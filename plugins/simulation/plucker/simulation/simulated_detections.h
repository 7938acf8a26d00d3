#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace simulation {

// What a line detector would report on a simulated scene, with the truth kept aside — for developing and
// scoring line matching without images. From a reference model with 3D lines (model_simulation.h), per
// image of a line's reference track (all images when the track is empty) that sees the 3D segment with
// both endpoints inside the image (and at least 20 px long):
//  - missed with probability `miss_probability`;
//  - shortened at each end by up to `truncation` of its length (uniform);
//  - split into two pieces with a gap of 5–20 % of its length, with probability `fragment_probability`;
//  - endpoints perturbed by Gaussian noise of `noise_px` per coordinate;
// plus, per image, `clutter_per_image` random segments (20–150 px) that image no 3D line, and for a
// fraction `twin_fraction` of the 3D lines a "twin": a parallel 3D segment offset so that it images
// `twin_offset_px` beside the original in the nearest camera (the parallel edges 3–5 px apart that
// confuse matchers).
// Twins are 3D lines of their own in the truth. SEGMENT_IDs are shuffled so that they carry no hint.
struct DetectionSimulationOptions {
  double noise_px = 0.5;
  double miss_probability = 0.1;
  double truncation = 0.15;
  double fragment_probability = 0.15;
  int clutter_per_image = 40;
  double twin_fraction = 0.1;
  double twin_offset_px = 4.0;
  uint64_t seed = 7;
};

struct SimulatedDetections {
  // The reference's cameras, images and points; segments with LINE3D_ID −1; no lines3D.
  colmap::Reconstruction model;
  // Which truth line each segment images (clutter is absent).
  std::map<std::pair<colmap::image_t, colmap::segment_t>, colmap::line3D_t> truth;
  // The truth lines: the reference's lines3D (same ids) and the twins (ids after them), with endpoints.
  std::map<colmap::line3D_t, colmap::Line3D> lines;
};

// False with a message if the reference has no 3D lines or an option is out of range.
bool SimulateLineDetections(const colmap::Reconstruction& reference, const DetectionSimulationOptions& options,
                            SimulatedDetections* out, std::string* error);

}  // namespace simulation
}  // namespace plucker
