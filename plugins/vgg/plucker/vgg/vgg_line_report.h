#pragma once

#include <string>
#include <vector>

#include "plucker/triangulation/algebraic_line_problem.h"
#include "plucker/vgg/vgg_dataset.h"

namespace plucker::vgg {

// The observations of line track `track` (segment endpoints as the measured points).
std::vector<LineObservation> LineTrackObservations(const VggDataset& data, size_t track);

// RMS over a track set of the perpendicular distances (pixels) from each observed segment endpoint to
// the reprojected line, as in the paper's Fig. 9. One row per method, plus "reference" for VGG's own
// 3D segments (.l3d) projected through the same cameras.
struct LineReportRow {
  std::string method;
  int tracks = 0;  // tracks with ≥ 2 views that were triangulated
  int failed = 0;  // tracks the method reported as degenerate or failed
  double rms_px = 0.0;
};

std::vector<LineReportRow> ReportLineReprojection(const VggDataset& data, const std::vector<std::string>& methods);

}  // namespace plucker::vgg
