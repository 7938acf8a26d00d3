#pragma once

// VGG's model house as plucker_line_bench measures line maps on it: the set as COLMAP would give it
// (cameras, poses, points; VGG's segments, tracks and reference lines kept aside as the judge), one
// map-lines run from a camera set, and its scores against VGG's tracks, judged with VGG's cameras
// (segment_transfer.h) whatever cameras the run had.
#include <chrono>
#include <string>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/line_track_scoring.h"
#include "plucker/evaluation/segment_labels.h"
#include "plucker/steps/map_lines.h"
#include "plucker/vgg/vgg_import.h"

namespace plucker {
namespace line_bench {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point start);

struct House {
  vgg::VggImport imported;
  colmap::Reconstruction model;  // cameras, images, points: what COLMAP gives
  std::string images;
};

// False (and a message on stderr) when the set cannot be read or imported.
bool LoadHouse(const std::string& dir, House* house);

// The scores of `map`'s tracks (segments in VGG's images) against VGG's.
evaluation::TrackScore ScoreOnHouse(const House& house, const colmap::Reconstruction& map,
                                    const colmap::LineMatches& matches);

// One map-lines run on the house with the given cameras (`model`: cameras, poses, points) and its
// scores, judged with VGG's cameras (segment_transfer.h) so that both camera sets face the same judge.
struct HouseRun {
  colmap::Reconstruction map;     // the estimate, with its own cameras
  colmap::Reconstruction judged;  // its segments in VGG's images (segment_transfer.h)
  evaluation::SegmentLabels labels;
  steps::MapLinesReport report;
  evaluation::TrackScore score;
  // The same, with the members in views where VGG does not annotate their track's line left unjudged
  // (TrackScoringOptions::judge_unannotated_views): a second figure, not issue 20's.
  evaluation::TrackScore score_annotated_views;
  colmap::LineDescriptors descriptors;  // the detector's, for --trace-row
  steps::MapLinesOptions options;       // as run, for --trace-row
  double seconds = 0.0;
};

// `maps` are the model's image maps: VGG's cameras need them, and then the segments come out in VGG's
// model pixels already; COLMAP's pixels are the images' (no maps), and its segments are taken to VGG's
// model pixels by VGG's maps. `purify` false: the purification pass off (line_track_purification.h) and
// the descriptor test too (unlike_segments.h), the matcher as it was before issue 20. `options`: map-lines' (threads,
// the gates), as the command line set them. False (and a message on stderr) when map-lines or the transfer fails.
bool RunHouse(const House& house, const colmap::Reconstruction& model, const colmap::ImageMaps& maps, bool vgg_cameras,
              steps::MapLinesOptions options, HouseRun* run, bool purify = true);

// The scores of a run on COLMAP's cameras (segments in the images' own pixels) against another judge:
// a model of the same images whose segments carry LINE3D_IDs and whose lines3D are those tracks' lines
// — say VGG's tracks triangulated under VGG's corner tracks re-adjusted with a lens-aware camera
// (tools/bench/hybrid/vgg_readjusted_reference.py --line-tracks, then plucker triangulate). The same
// rules as `score` (issue 11's), another reference. False (and a message on stderr) when the transfer
// fails.
bool ScoreWithJudge(const colmap::Reconstruction& judge, const HouseRun& run, evaluation::TrackScore* score);

}  // namespace line_bench
}  // namespace plucker
