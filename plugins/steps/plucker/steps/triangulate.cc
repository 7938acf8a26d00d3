#include "plucker/steps/triangulate.h"

#include <sstream>

#include "plucker/ceres/line_ml.h"
#include "plucker/triangulation/line_triangulators.h"
#include "plucker/triangulation/point_triangulators.h"

namespace plucker {
namespace steps {

Status CheckTriangulateOptions(const TriangulateOptions& options) {
  RegisterCeresLineTriangulators();
  LineMethod line_method;
  if (Status status = LineTriangulators().Get(options.line_method, &line_method); !status.ok()) return status;
  PointTriangulator point_method = nullptr;
  if (options.point_method == "none") return Status::Ok();
  if (Status status = PointTriangulators().Get(options.point_method, &point_method); !status.ok()) {
    return Status::Error(status.message().substr(0, status.message().size() - 1) + ", or none)");
  }
  return Status::Ok();
}

std::string TriangulateReport::Summary() const {
  std::ostringstream out;
  if (points_done) {
    out << "points: " << points.triangulated << " of " << points.tracks << " triangulated with " << point_method
        << "\n";
  }
  if (lines_done) {
    out << "lines: " << lines.triangulated << " of " << lines.tracks << " tracks triangulated with " << line_method;
    if (!lines.degenerate.empty()) out << "; " << lines.degenerate.size() << " degenerate (skipped, named above)";
    if (!lines.notes.empty()) out << "; " << lines.notes.size() << " kept clear of the camera centres";
    out << "\n";
  }
  return out.str();
}

Status Triangulate(const TriangulateOptions& options, colmap::Reconstruction* model, TriangulateReport* report,
                   const StageProgress& progress) {
  *report = TriangulateReport();
  report->point_method = options.point_method;
  report->line_method = options.line_method;
  if (Status status = CheckTriangulateOptions(options); !status.ok()) return status;
  const ConfigurableLineTriangulator triangulate_lines = FindConfigurableLineTriangulatorWithCeres(options.line_method);
  const bool with_points = options.point_method != "none";
  const PointTriangulator triangulate_points = with_points ? FindPointTriangulator(options.point_method) : nullptr;
  auto stage = [&progress](const char* name) {
    return [&progress, name](int done, int total) {
      if (progress) progress(name, done, total);
    };
  };
  if (with_points) {
    report->points =
        model::TriangulateModelPoints(triangulate_points, model, stage("triangulate points"), options.num_threads);
    report->points_done = true;
  }
  if (options.lines) {
    report->lines = model::TriangulateModelLines(triangulate_lines, options.line_options, model,
                                                 stage("triangulate lines"), options.num_threads);
    report->lines_done = true;
  }
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
