#pragma once

// `plucker map-lines` with its per-image work done elsewhere: the client's side of a cluster run
// (plucker.distributed runs it on Dask). The client holds the model and makes the tasks
// (map_lines_tasks.h); workers run them in any order, anywhere; the client takes their results back in
// any order, merges them in IMAGE_ID and image-pair order, and builds the map (tracks, consolidation,
// ml, refinement). MapLines (map_lines.h) calls the same pieces in one process — DetectModelImage,
// CollectModelLines, PrepareLineMatching, MatchImagePair, FinishLineMatching, MapMatchedLines — so the
// model, descriptors and matches a job gives are MapLines' bit for bit.
//
// Example (one process; a cluster runs RunDetectionTask and RunMatchingTask on its workers):
//   if (Status s = steps::MapLinesJob::Check("images/", options); !s.ok()) return s;
//   steps::MapLinesJob job(model, "images/", maps, options);
//   for (colmap::image_t id : job.ImageIds()) {
//     std::string task, result;
//     job.DetectionTask(id, /*ship=*/false, &task);
//     steps::RunDetectionTask(task, &result);
//     job.AddDetection(result);
//   }
//   job.PrepareMatching();
//   for (colmap::image_t id : job.MatchingImageIds()) { ... RunMatchingTask ... job.AddMatching(result); }
//   steps::MapLinesReport report;
//   job.Finish(&model, &descriptors, &report);

#include <map>
#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/matching/match_model_lines.h"
#include "plucker/steps/map_lines.h"
#include "plucker/steps/map_lines_tasks.h"

namespace plucker {
namespace steps {

class MapLinesJob {
 public:
  // `images_dir` as the workers see it (and the client, to ship images or check the folder).
  MapLinesJob(colmap::Reconstruction model, std::string images_dir, colmap::ImageMaps maps, MapLinesOptions options);
  MapLinesJob(const MapLinesJob&) = delete;
  MapLinesJob& operator=(const MapLinesJob&) = delete;

  // What MapLines refuses before any work: bad options, no images folder (seen from the client).
  static Status Check(const std::string& images_dir, const MapLinesOptions& options);

  // ---- Detection: one task per image, ascending IMAGE_ID.
  std::vector<colmap::image_t> ImageIds() const;
  // `ship`: the client reads the file now and the task carries its bytes (no shared file system).
  Status DetectionTask(colmap::image_t image_id, bool ship, std::string* task) const;
  // A result of RunDetectionTask, in any order; one for an image that has one already replaces it (a
  // task a cluster ran twice gives the same bytes).
  Status AddDetection(const std::string& result);
  int detections() const { return static_cast<int>(detections_.size()); }

  // ---- Matching: after every image's detection, the segments merged in IMAGE_ID order, views and
  // neighbours built; fails as MapLines fails (no usable image, matching refuses the input).
  Status PrepareMatching();
  // The images that lead at least one image pair: one task each.
  std::vector<colmap::image_t> MatchingImageIds() const;
  Status MatchingTask(colmap::image_t image_id, std::string* task) const;
  Status AddMatching(const std::string& result);

  // ---- The map, once every matching result is in: as MapLines leaves `model`, `descriptors` (may be
  // null) and `report` (its warnings the same; its times the client's). Model untouched on error.
  Status Finish(colmap::Reconstruction* model, colmap::LineDescriptors* descriptors, MapLinesReport* report,
                const StageProgress& progress = {}, const StageSnapshot& snapshot = {});

  // The detection report so far (after PrepareMatching: every image's).
  const opencv::LineDetectionReport& detection_report() const { return report_.detection; }

 private:
  colmap::Reconstruction model_;
  std::string images_dir_;
  colmap::ImageMaps maps_;
  MapLinesOptions options_;
  double start_seconds_ = 0.0;
  std::map<colmap::image_t, opencv::ImageDetection> detections_;
  MapLinesReport report_;
  colmap::Reconstruction work_;  // the model with the detected segments
  opencv::ModelLines lines_;     // their descriptors, which the views point into
  bool prepared_ = false;
  matching::LineMatchingSetup setup_;
  std::map<colmap::image_t, int> view_of_image_;
  std::vector<matching::PairMatches> pair_results_;
  std::vector<char> have_pair_;
};

}  // namespace steps
}  // namespace plucker
