#include "plucker/model/poorly_determined_lines.h"

#include <cmath>
#include <limits>
#include <string>

namespace plucker {
namespace model {
namespace {

// The point of `line` closest to `x` (a finite line: d ≠ 0).
Eigen::Vector3d OnLine(const PluckerLine& line, const Eigen::Vector3d& x) {
  const Eigen::Vector3d u = line.UnitDirection();
  const Eigen::Vector3d origin = line.PointClosestToOrigin();
  return origin + u * u.dot(x - origin);
}

}  // namespace

LineConditioning ModelLineConditioning(const colmap::Reconstruction& model, const ImageProjections& projections,
                                       const colmap::Line3D& line) {
  LineConditioning unusable;
  unusable.sigma = unusable.relative_sigma = std::numeric_limits<double>::infinity();
  std::vector<LineObservation> views;
  std::string error;
  if (!LineTrackObservations(model, projections, line, &views, &error)) return unusable;
  if (!line.line.IsFinite() || !(line.line.direction().norm() > 0.0)) return unusable;
  Eigen::Vector3d p1 = OnLine(line.line, line.p1);
  Eigen::Vector3d p2 = OnLine(line.line, line.p2);
  if (!((p2 - p1).norm() > 0.0)) {
    const LineFit fit = FitLineToTrack(views, line.line);
    p1 = fit.p1;
    p2 = fit.p2;
  }
  return MeasureLineConditioning(p1, p2, views);
}

std::vector<colmap::line3D_t> FindPoorlyDeterminedLines(const colmap::Reconstruction& model,
                                                        double max_relative_sigma) {
  std::vector<colmap::line3D_t> ids;
  if (!(max_relative_sigma > 0.0) || !std::isfinite(max_relative_sigma) || model.lines3D.empty()) return ids;
  const ImageProjections projections = MakeImageProjections(model);
  for (const auto& [id, line] : model.lines3D) {  // std::map: ascending ids
    const LineConditioning conditioning = ModelLineConditioning(model, projections, line);
    // A line seen in fewer than two usable views is the adjuster's to report (unobservable), not this.
    if (conditioning.views_used >= 2 && conditioning.relative_sigma > max_relative_sigma) ids.push_back(id);
  }
  return ids;
}

}  // namespace model
}  // namespace plucker
