#include "options_line_matching.h"

#include <CLI/CLI.hpp>

#include "option_checks.h"

namespace plucker::cli {

void AddLineMatchingOptions(CLI::App* app, matching::LineMatchingOptions* o, bool with_min_length) {
  const char* group = "Line matching";
  app->add_option("--neighbors", o->num_neighbors,
                  "match each image with this many others, those sharing the most 3D points (linear cost)")
      ->type_name("N")
      ->check(IntegerAtLeast(1))
      ->group(group);
  if (with_min_length) {
    app->add_option("--min-length", o->min_segment_length_px, "shorter segments are not matched (pixels)")
        ->type_name("PX")
        ->check(FiniteAtLeast(0.0))
        ->group(group);
  }
  app->add_option("--min-overlap", o->min_overlap,
                  "epipolar overlap of a segment pair (intersection over union, in both images)")
      ->type_name("RATIO")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--min-plane-angle", o->min_plane_angle_deg,
                  "smallest angle between a viewing ray and the other segment's plane (degrees)")
      ->type_name("DEG")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_flag("--polarity", o->use_polarity,
                "match only segments of one orientation (p1 -> p2 with the darker side on the left, as "
                "detect-lines writes them): two edges of opposite contrast never match")
      ->group(group);
  app->add_option("--support-distance", o->support_distance_px,
                  "a segment in a third view supports a pair when within this of its projected line (pixels)")
      ->type_name("PX")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--support-views", o->min_support_views, "third views a pair needs for support")
      ->type_name("N")
      ->check(IntegerAtLeast(0))
      ->group(group);
  app->add_option("--margin", o->uniqueness_margin,
                  "the runner-up (another line) must score at most (1 - margin) x the best")
      ->type_name("RATIO")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--max-descriptor-distance", o->max_descriptor_distance,
                  "LBD Hamming distance a pair may have, of 256 (-1: no limit; used when the model has descriptors)")
      ->type_name("N")
      ->check(IntegerAtLeast(-1))
      ->group(group);
  app->add_option("--max-track-error", o->max_track_reprojection_px,
                  "a track's line must pass within this of every member's endpoints (pixels; 0: no check)")
      ->type_name("PX")
      ->check(FiniteAtLeast(0.0))
      ->group(group);
  app->add_option("--min-views", o->min_track_views, "tracks seen in fewer images are dropped")
      ->type_name("N")
      ->check(IntegerAtLeast(2))
      ->group(group);
}

CLI::Option* AddDescriptorMarginOption(CLI::App* app, matching::LineMatchingOptions* o) {
  return app
      ->add_option("--descriptor-margin", o->purity_descriptor_margin,
                   "after the lines' refinement, a segment leaves its track when its LBD distance to the nearest "
                   "fellow member in another image exceeds the track's median such distance by more than this many "
                   "bits and the line of the track's other images misses it by more than the track's median member "
                   "(0: no such test; run --images leaves it out unless given: docs/line_matching.md)")
      ->type_name("BITS")
      ->check(IntegerAtLeast(0))
      ->group("Line map");
}

}  // namespace plucker::cli
