#include "options_line_detection.h"

#include <vector>

#include <CLI/CLI.hpp>

#include "option_checks.h"

#ifdef PLUCKER_HAVE_OPENCV
#include "plucker/opencv/line_detectors.h"
#endif

namespace plucker::cli {

void AddLineDetectionOptions(CLI::App* app, LineDetectionFlags* flags, bool with_threads) {
  const char* group = "Detection";
#ifdef PLUCKER_HAVE_OPENCV
  std::vector<std::string> detectors;
  for (const opencv::LineDetectorInfo& detector : opencv::LineDetectors()) detectors.push_back(detector.name);
  flags->detector = opencv::kDefaultLineDetector;
#else
  const std::vector<std::string> detectors = {"edlines", "lsd", "fld"};
#endif
  app->add_option("--detector", flags->detector,
                  "line detector: edlines = EDLines (EdgeDrawing), lsd = LSD, fld = Fast Line Detector")
      ->type_name("NAME")
      ->check(MethodName("line detector", detectors))
      ->group(group);
  app->add_option("--min-length", flags->min_length, "shortest segment kept, in pixels of the undistorted image")
      ->type_name("PX")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--max-segments", flags->max_segments, "per image, keep only the N longest segments (0: all)")
      ->type_name("N")
      ->check(IntegerAtLeast(0))
      ->group(group);
  app->add_option("--max-image-size", flags->max_image_size,
                  "detect on a copy whose longer side is at most PX pixels, endpoints scaled back (0: full size)")
      ->type_name("PX")
      ->check(IntegerInRange(0, 65536))
      ->group(group);
  app->add_option("--max-megapixels", flags->max_megapixels,
                  "skip (and name) images larger than this, seen from their header before decoding")
      ->type_name("MP")
      ->check(IntegerInRange(1, 4096))
      ->group(group);
  app->add_flag("--subpixel", flags->subpixel,
                "move each segment onto the centre of its edge's intensity step (exact on clean edges)")
      ->group(group);
  app->add_option("--edge-samples", flags->edge_samples,
                  "per segment, up to N points of its edge between the endpoints (lines2D_samples.txt): the "
                  "curvature that a bundle adjustment with free intrinsics fits the distortion to (0: none)")
      ->type_name("N")
      ->check(IntegerInRange(0, 32))
      ->group(group);
  if (with_threads) {
    app->add_option("--threads", flags->threads,
                    "images processed in parallel (0, the default: all cores; results do not depend on it)")
        ->type_name("N")
        ->check(IntegerInRange(0, kMaxThreads))
        ->group(group);
  }
}

#ifdef PLUCKER_HAVE_OPENCV
opencv::LineDetectionOptions ToLineDetectionOptions(const LineDetectionFlags& flags) {
  opencv::LineDetectionOptions options;
  options.detector = flags.detector;
  options.min_length_px = flags.min_length;
  options.max_segments = flags.max_segments;
  options.max_image_size = flags.max_image_size;
  options.max_image_pixels = static_cast<uint64_t>(flags.max_megapixels) << 20;
  options.num_threads = flags.threads;
  options.subpixel = flags.subpixel;
  options.edge_samples = flags.edge_samples;
  return options;
}
#endif

}  // namespace plucker::cli
