#include "plucker/steps/map_lines.h"
#include "plucker/base/steady_clock.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace plucker {
namespace steps {

std::string MapLinesReport::Summary() const {
  int fewest = -1, most = 0;
  for (const opencv::ImageDetectionReport& image : detection.images) {
    if (!image.skipped.empty()) continue;
    fewest = fewest < 0 ? image.segments : std::min(fewest, image.segments);
    most = std::max(most, image.segments);
  }
  char buffer[512];
  std::snprintf(
      buffer, sizeof(buffer), "detection: %d images (%d skipped), %zu segments (%.1f per image, %d to %d), %.2f s\n",
      detection.images_detected, detection.images_skipped, detection.segments,
      detection.images_detected > 0 ? static_cast<double>(detection.segments) / detection.images_detected : 0.0,
      std::max(fewest, 0), most, seconds_detection);
  std::string out = buffer;
  out += map.Summary();
  std::snprintf(buffer, sizeof(buffer), "map-lines: %.2f s in all\n", seconds_total);
  return out + buffer;
}

Status MapLines(colmap::Reconstruction* model, const std::string& images_dir, const colmap::ImageMaps& maps,
                const MapLinesOptions& options, colmap::LineDescriptors* descriptors, MapLinesReport* report,
                const StageProgress& progress, const StageSnapshot& snapshot) {
  *report = MapLinesReport();
  const double start = SteadySeconds();
  opencv::LineDetectionOptions detection = options.detection;
  detection.compute_descriptors = true;
  if (detection.num_threads <= 0) detection.num_threads = options.map.num_threads;
  opencv::ModelLines lines;
  const Status detected = opencv::DetectModelLines(*model, images_dir, maps, detection, &lines, &report->detection,
                                                   [&](int done, int total) {
                                                     if (progress) progress("detect lines", done, total);
                                                   });
  report->seconds_detection = SteadySeconds() - start;
  for (const opencv::ImageDetectionReport& image : report->detection.images) {
    if (!image.skipped.empty()) report->warnings.push_back("skipped " + image.skipped);
  }
  if (!detected.ok()) return detected;

  colmap::Reconstruction work = *model;
  work.segments2D = std::move(lines.segments2D);
  work.lines3D.clear();
  if (snapshot) snapshot("detected", work);
  if (Status status = BuildLineMap(&work, &lines.descriptors, options.map, &report->map, progress, snapshot);
      !status.ok()) {
    return status;
  }
  report->warnings.insert(report->warnings.end(), report->map.warnings.begin(), report->map.warnings.end());
  *model = std::move(work);
  if (descriptors) *descriptors = std::move(lines.descriptors);
  report->seconds_total = SteadySeconds() - start;
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
