#pragma once

// Each observation's residual in a model, and each kind's robust residual scale: what the observation
// filter (observation_filter.h) thresholds and what the automatic robust loss (steps/refine.h) sets
// its scale from.
//
// Residuals, r ≥ 0, in pixels:
//   point:   the reprojection distance of the observation (the distorted image, the points' residual in
//            the bundle adjustment); +∞ behind the camera;
//   segment: the larger of its two endpoints' perpendicular distances to its 3D line's projection (the
//            pinhole image, model_views.h, as the line residual); +∞ when the line passes through the
//            camera centre.
// Observations that name something the model does not hold count 0 (the model checks refuse such
// tracks before any refinement).
//
// Scale: σ̂ = 1.4826 · median r. Outliers up to half of the observations do not move it. It is the
// standard deviation for a 1D Gaussian |r|; for Gaussian noise of σ per pixel coordinate it is 1.75 σ
// for points (r a 2D distance) and 1.56 σ for segments (r the larger of two 1D distances).

#include <vector>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/model/model_views.h"

namespace plucker {
namespace model {

double PointObservationResidual(const ImageProjections& projections, const colmap::Reconstruction& model,
                                const colmap::Point3D& point, const colmap::TrackElement& element);
double SegmentObservationResidual(const ImageProjections& projections, const colmap::Reconstruction& model,
                                  const colmap::Line3D& line, const colmap::LineTrackElement& element);

// 1.4826 · the median of `residuals` (0 for none). Takes a copy: the median reorders it.
double RobustResidualScale(std::vector<double> residuals);

struct KindResidualScale {
  int observations = 0;
  double sigma_px = 0.0;  // σ̂; 0 without observations
};
struct ResidualScales {
  KindResidualScale points;
  KindResidualScale lines;
};
ResidualScales MeasureResidualScales(const colmap::Reconstruction& model);

}  // namespace model
}  // namespace plucker
