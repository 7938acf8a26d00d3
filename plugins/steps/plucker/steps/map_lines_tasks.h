#pragma once

// The two kinds of task a cluster runs for map-lines (map_lines_job.h holds the client's side), as
// bytes in and bytes out, so that any engine can carry them (plucker.distributed: Dask) and a task is a
// pure function of its bytes:
//
//   detection  one image: its camera, name, image map, the detection options, the images folder as
//              the workers see it (or the file's bytes, shipped by the client) → its segments and LBD
//              descriptors, or why it was skipped (opencv::DetectModelImage).
//   matching   one image v: every pair (v, w) that v leads in the neighbour list, with the views these
//              pairs read (v, each w, their support views: camera, pose, depth range, segments'
//              endpoints and descriptors) and the matching options → each pair's accepted matches and
//              counts (matching::MatchImagePair).
//
// Numbers cross as their bytes, so a worker computes exactly what the client would (views are rebuilt
// with matching::MakeMatchingSegment, as BuildMatchingViews builds them). Both ends must be one plucker
// build: a task names the version and the options' layout, and a worker refuses another's. A task that
// does not decode is an error (a Status naming what is wrong); an image that does not decode is not:
// its result says why it was skipped, as the CLI says it.

#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/matching/image_pair_matching.h"
#include "plucker/matching/match_model_lines.h"
#include "plucker/opencv/model_line_detection.h"

namespace plucker {
namespace steps {

// ---- Detection
// `shipped` null: the worker reads images_dir/NAME.
std::string EncodeDetectionTask(const colmap::Camera& camera, const colmap::Image& image, const colmap::ImageMap* map,
                                const std::string& images_dir, const opencv::LineDetectionOptions& options,
                                const opencv::ShippedImage* shipped);
// The worker's side: decodes the task, detects, encodes the result.
Status RunDetectionTask(const std::string& task, std::string* result);
Status DecodeImageDetection(const std::string& result, opencv::ImageDetection* detection);

// ---- Matching
// The pairs of setup.neighbors.pairs whose first view is `v`, in pair order (what one task matches).
std::vector<int> PairsLedBy(const matching::LineMatchingSetup& setup, int v);
std::string EncodeMatchingTask(const matching::LineMatchingSetup& setup, int v,
                               const matching::LineMatchingOptions& options);
Status RunMatchingTask(const std::string& task, std::string* result);
struct MatchingTaskResult {
  colmap::image_t image_id = 0;
  std::vector<int> pairs;                      // indices into setup.neighbors.pairs
  std::vector<matching::PairMatches> matches;  // one per pair
};
Status DecodeMatchingResult(const std::string& result, MatchingTaskResult* out);

}  // namespace steps
}  // namespace plucker
