#pragma once

// What map_lines (bind_mapping.cc) and the cluster runner's MapLinesJob (bind_distributed.cc) share:
// the result type (plucker.LineMapResult) and the one place where their keyword arguments become
// steps::MapLinesOptions, as the CLI's map-lines makes them.
#include <optional>
#include <string>

#include "arrays.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/matching/line_matching_options.h"
#include "plucker/opencv/model_line_detection.h"
#include "plucker/steps/map_lines.h"

namespace plucker::python {

struct MappingResult {
  steps::MapLinesReport report;
  ArrayOut<uint8_t> descriptors;             // (S, 32), in segments2D order
  colmap::LineDescriptors line_descriptors;  // the same, for writing lines2D_descriptors.bin
};

struct MapLinesArguments {
  std::string detector = opencv::kDefaultLineDetector;
  double min_length_px = 20.0;
  int max_segments = 0;
  int max_image_size = 0;
  uint64_t max_image_pixels = opencv::LineDetectionOptions{}.max_image_pixels;
  bool subpixel = false;
  int edge_samples = 0;
  std::optional<matching::LineMatchingOptions> matching;
  double max_segment_error_px = 1.5;
  double max_line_length_fraction = 0.0;
  double min_line_plane_angle_deg = LineTriangulationOptions{}.min_plane_angle_deg;
  int num_threads = 0;
};

// One thread count for every stage (0: one per hardware thread), min_length_px for detection and
// matching alike: the CLI's rules.
steps::MapLinesOptions MapLinesOptionsOf(const MapLinesArguments& arguments);

}  // namespace plucker::python
