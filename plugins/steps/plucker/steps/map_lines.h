#pragma once

// `plucker map-lines` as a library call: a posed COLMAP model and its images in, a refined 3D line map
// out. Detection (plucker/opencv/model_line_detection.h: segments and LBD descriptors in each camera's
// undistorted pinhole image, endpoints back in the model's pixels) followed by BuildLineMap
// (line_map.h: match, triangulate, refine, drop outliers, retriangulate). Both are made of per-image
// pieces that a cluster runner calls on its workers (map_lines_job.h), with the same output.
//
// Example:
//   colmap::Reconstruction model;            // cameras, posed images, points (for neighbour views)
//   colmap::ReadModel("sparse/0", &model);
//   colmap::ImageMaps maps;                  // image_maps.txt beside the model, if any
//   colmap::ReadImageMaps("sparse/0", &maps);
//   steps::MapLinesReport report;
//   colmap::LineDescriptors descriptors;
//   Status status = steps::MapLines(&model, "images/", maps, {}, &descriptors, &report);
//   if (!status.ok()) std::cerr << status.message() << "\n";
//   std::cerr << report.Summary();
//   colmap::WriteModel("lines/", model, colmap::ModelFormat::kText, &descriptors);

#include <string>

#include "plucker/base/status.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/opencv/model_line_detection.h"
#include "plucker/steps/line_map.h"

namespace plucker {
namespace steps {

struct MapLinesOptions {
  opencv::LineDetectionOptions detection;
  LineMapOptions map;
};

struct MapLinesReport {
  opencv::LineDetectionReport detection;
  LineMapReport map;
  std::vector<std::string> warnings;  // skipped images, then the map's warnings
  double seconds_detection = 0.0;
  double seconds_total = 0.0;

  std::string Summary() const;
};

// Replaces the model's segments and lines: detected segments (LINE3D_ID set for those in the map) and
// the map's lines3D; cameras, poses and points are kept. `descriptors` (may be null) receives the
// segments' LBD descriptors, for writing lines2D_descriptors.bin. Images that are missing, unreadable or
// of the wrong size are skipped and listed in report->warnings; the rest completes. Fails (model
// untouched) when detection cannot run at all (no images folder, no usable image, bad options) or the
// map cannot be built; the message names the folder, image or step.
Status MapLines(colmap::Reconstruction* model, const std::string& images_dir, const colmap::ImageMaps& maps,
                const MapLinesOptions& options, colmap::LineDescriptors* descriptors, MapLinesReport* report,
                const StageProgress& progress = {}, const StageSnapshot& snapshot = {});

}  // namespace steps
}  // namespace plucker
