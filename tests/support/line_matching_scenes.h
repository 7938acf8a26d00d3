#pragma once

// Shared by the line matching tests: a simulated scene with detector-like segments (truth kept aside),
// and the matching views built from it.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "plucker/pipeline/line_matching/matching_view.h"
#include "plucker/pipeline/line_matching/simulated_detections.h"
#include "plucker/pipeline/model_simulation.h"

namespace plucker {
namespace pipeline {
namespace testing {

// The exact scene (SimulateScene) and its detections. Clean detections: no noise, misses, clutter,
// truncation, fragments or twins, so that every true segment is the exact image of its 3D segment.
inline DetectionSimulationOptions CleanDetections() {
  DetectionSimulationOptions clean;
  clean.noise_px = 0.0;
  clean.miss_probability = 0.0;
  clean.truncation = 0.0;
  clean.fragment_probability = 0.0;
  clean.clutter_per_image = 0;
  clean.twin_fraction = 0.0;
  return clean;
}

inline SimulatedDetections SimulateDetections(const SimulationOptions& scene, const DetectionSimulationOptions& detection) {
  colmap::Reconstruction truth;
  std::string error;
  EXPECT_TRUE(SimulateScene(scene, &truth, &error)) << error;
  SimulatedDetections out;
  EXPECT_TRUE(SimulateLineDetections(truth, detection, &out, &error)) << error;
  return out;
}

inline SimulationOptions Scene(const std::string& name, int views, int lines, const std::string& camera = "PINHOLE") {
  SimulationOptions options;
  options.scene = name;
  options.views = views;
  options.lines = lines;
  options.points = 300;
  options.noise_px = 0.0;
  options.camera_model = camera;
  return options;
}

inline std::vector<MatchingView> Views(const colmap::Reconstruction& model, const LineMatchingOptions& options = {}) {
  std::vector<MatchingView> views;
  std::string error;
  EXPECT_TRUE(BuildMatchingViews(model, nullptr, options, &views, &error)) << error;
  return views;
}

// The index of the segment with this SEGMENT_ID in a view, or −1.
inline int SegmentIndexOf(const MatchingView& view, colmap::segment_t id) {
  for (size_t k = 0; k < view.segments.size(); ++k) {
    if (view.segments[k].segment_id == id) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace testing
}  // namespace pipeline
}  // namespace plucker
