#pragma once

// Step: triangulate every point track and every line track of a model, in place.
//
// Stages (StageProgress): "triangulate points", then "triangulate lines", each counting tracks.
//
// Example:
//   steps::TriangulateOptions options;             // ml lines, trifocal points
//   steps::TriangulateReport report;
//   Status status = steps::Triangulate(options, &model, &report);
//   if (!status.ok()) std::cerr << status.message() << "\n";   // an unknown method: nothing was done
//   for (const std::string& w : report.Warnings()) std::cerr << w << "\n";
//   std::cerr << report.Summary();

#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/model/model_line_triangulation.h"
#include "plucker/model/model_point_triangulation.h"
#include "plucker/steps/stage_progress.h"
#include "plucker/triangulation/algebraic_line_problem.h"

namespace plucker {
namespace steps {

struct TriangulateOptions {
  std::string line_method = "ml";         // the best: maximum likelihood from OPTa (plugins/ceres)
  LineTriangulationOptions line_options;  // degenerate tracks (--min-line-plane-angle)
  std::string point_method = "trifocal";  // "none": keep the input points
  bool lines = true;                      // false: leave the model's lines as they are (run, after building a line map)
  int num_threads = 0;                    // 0: all cores; the result does not depend on it
};

struct TriangulateReport {
  bool points_done = false;  // false with point_method "none"
  bool lines_done = false;   // false with lines = false
  std::string point_method;
  std::string line_method;
  model::ModelPointTriangulationReport points;
  model::ModelLineTriangulationReport lines;

  // "points: 180 of 200 triangulated with trifocal\nlines: ...\n" for what was done.
  std::string Summary() const;
};

// An error for an unknown method, the message listing the known ones (Registry::Get): "unknown line
// triangulation method 'optb' (known: lin, lina, opta, opta-enum, ml)".
Status CheckTriangulateOptions(const TriangulateOptions& options);

// An error (model untouched) for an unknown method (CheckTriangulateOptions).
Status Triangulate(const TriangulateOptions& options, colmap::Reconstruction* model, TriangulateReport* report,
                   const StageProgress& progress = {});

}  // namespace steps
}  // namespace plucker
