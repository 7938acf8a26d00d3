#pragma once

// The line-detection options shared by `detect-lines`, `map-lines` and `run --images`: --detector,
// --min-length, --max-segments, --max-image-size, --max-megapixels, --subpixel,
// --edge-samples and (detect-lines only; the others have
// one --threads for every stage) --threads. Values are checked at parse time.
#include <string>

namespace CLI {
class App;
}

namespace plucker::cli {

struct LineDetectionFlags {
  std::string detector = "edlines";  // opencv::kDefaultLineDetector when OpenCV is there
  double min_length = 20.0;
  int max_segments = 0;
  int max_image_size = 0;
  int max_megapixels = 256;  // 2^28 pixels: opencv::LineDetectionOptions::max_image_pixels
  bool subpixel = false;
  int edge_samples = 0;
  int threads = 0;  // 0: one per hardware thread
};

void AddLineDetectionOptions(CLI::App* app, LineDetectionFlags* flags, bool with_threads);

}  // namespace plucker::cli

#ifdef PLUCKER_HAVE_OPENCV
#include "plucker/opencv/model_line_detection.h"

namespace plucker::cli {

opencv::LineDetectionOptions ToLineDetectionOptions(const LineDetectionFlags& flags);
#endif

}  // namespace plucker::cli
