#include "plucker/model/residual_scale.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "plucker/base/upper_median.h"
#include "plucker/geometry/projective_camera.h"

namespace plucker {
namespace model {

namespace {
constexpr double kMadToSigma = 1.4826;
}  // namespace

double PointObservationResidual(const ImageProjections& projections, const colmap::Reconstruction& model,
                                const colmap::Point3D& point, const colmap::TrackElement& element) {
  const auto projection = projections.find(element.image_id);
  const auto image = model.images.find(element.image_id);
  if (projection == projections.end() || image == model.images.end() ||
      element.point2D_idx >= image->second.points2D.size()) {
    return 0.0;
  }
  const Eigen::Vector3d in_cam = projection->second.R * point.xyz + projection->second.t;
  if (!(in_cam.z() > 0.0)) return std::numeric_limits<double>::infinity();
  return (projection->second.camera->ImgFromCam(in_cam) - image->second.points2D[element.point2D_idx].xy).norm();
}

double SegmentObservationResidual(const ImageProjections& projections, const colmap::Reconstruction& model,
                                  const colmap::Line3D& line, const colmap::LineTrackElement& element) {
  const auto projection = projections.find(element.image_id);
  const auto segment = model.segments2D.find({element.image_id, element.segment_id});
  if (projection == projections.end() || segment == model.segments2D.end()) return 0.0;
  Eigen::Vector3d l = ProjectLine(projection->second.P, line.line);
  const double norm = l.head<2>().norm();
  if (!(norm > 0.0)) return std::numeric_limits<double>::infinity();
  l /= norm;
  const colmap::Camera& camera = *projection->second.camera;
  const double d1 = std::abs(l.dot(ToPinholeImage(camera, segment->second.p1).homogeneous()));
  const double d2 = std::abs(l.dot(ToPinholeImage(camera, segment->second.p2).homogeneous()));
  return std::max(d1, d2);
}

double RobustResidualScale(std::vector<double> residuals) {
  if (residuals.empty()) return 0.0;
  return kMadToSigma * UpperMedian(std::move(residuals));
}

ResidualScales MeasureResidualScales(const colmap::Reconstruction& model) {
  const ImageProjections projections = MakeImageProjections(model);
  std::vector<double> points;
  for (const auto& [id, point] : model.points3D) {
    for (const auto& e : point.track) points.push_back(PointObservationResidual(projections, model, point, e));
  }
  std::vector<double> lines;
  for (const auto& [id, line] : model.lines3D) {
    for (const auto& e : line.track) lines.push_back(SegmentObservationResidual(projections, model, line, e));
  }
  ResidualScales scales;
  scales.points = {static_cast<int>(points.size()), RobustResidualScale(std::move(points))};
  scales.lines = {static_cast<int>(lines.size()), RobustResidualScale(std::move(lines))};
  return scales;
}

}  // namespace model
}  // namespace plucker
