#include "plucker/model/model_views.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "plucker/geometry/projective_camera.h"

namespace plucker {
namespace model {

Matrix34d PinholeProjection(const colmap::Camera& camera, const colmap::Image& image) {
  Matrix34d Rt;
  Rt << image.cam_from_world.RotationMatrix(), image.cam_from_world.translation;
  return camera.CalibrationMatrix() * Rt;
}

Eigen::Vector2d ToPinholeImage(const colmap::Camera& camera, const Eigen::Vector2d& pixel) {
  return (camera.CalibrationMatrix() * camera.CamFromImg(pixel)).hnormalized();
}

ImageProjections MakeImageProjections(const colmap::Reconstruction& model) {
  ImageProjections projections;
  projections.reserve(model.images.size());
  for (const auto& [id, image] : model.images) {
    const auto camera = model.cameras.find(image.camera_id);
    if (camera == model.cameras.end()) continue;
    ImageProjection& projection = projections[id];
    projection.R = image.cam_from_world.RotationMatrix();
    projection.t = image.cam_from_world.translation;
    Matrix34d Rt;
    Rt << projection.R, projection.t;
    projection.P = camera->second.CalibrationMatrix() * Rt;
    projection.camera = &camera->second;
  }
  return projections;
}

bool LineTrackObservations(const colmap::Reconstruction& model, const ImageProjections& projections,
                           const colmap::Line3D& line, std::vector<LineObservation>* views, std::string* error) {
  views->clear();
  for (const colmap::LineTrackElement& element : line.track) {
    const auto image = projections.find(element.image_id);
    const auto segment = model.segments2D.find({element.image_id, element.segment_id});
    if (image == projections.end() || segment == model.segments2D.end()) {
      *error = "line " + std::to_string(line.line3D_id) + ": track references " +
               (image == projections.end() ? "missing image " + std::to_string(element.image_id)
                                           : "missing segment " + std::to_string(element.segment_id) + " of image " +
                                                 std::to_string(element.image_id));
      return false;
    }
    const colmap::Camera& camera = *image->second.camera;
    LineObservation view;
    view.P = image->second.P;
    view.width = static_cast<double>(camera.width);
    view.height = static_cast<double>(camera.height);
    view.points = {ToPinholeImage(camera, segment->second.p1), ToPinholeImage(camera, segment->second.p2)};
    views->push_back(view);
  }
  return true;
}

bool LineTrackObservations(const colmap::Reconstruction& model, const colmap::Line3D& line,
                           std::vector<LineObservation>* views, std::string* error) {
  ImageProjections projections;
  for (const colmap::LineTrackElement& element : line.track) {
    const auto image = model.images.find(element.image_id);
    if (image == model.images.end() || projections.count(element.image_id) > 0) continue;
    const auto camera = model.cameras.find(image->second.camera_id);
    if (camera == model.cameras.end()) continue;
    ImageProjection& projection = projections[element.image_id];
    projection.P = PinholeProjection(camera->second, image->second);
    projection.camera = &camera->second;
  }
  return LineTrackObservations(model, projections, line, views, error);
}

LineFit FitLineToTrack(const std::vector<LineObservation>& views, const PluckerLine& line) {
  LineFit fit;
  const Eigen::Vector3d origin = line.PointClosestToOrigin();
  const Eigen::Vector3d direction = line.UnitDirection();
  double t_min = std::numeric_limits<double>::infinity();
  double t_max = -t_min;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (const LineObservation& view : views) {
    const Eigen::Vector3d l = ProjectLine(view.P, line);
    const Eigen::Vector3d center = CameraCenter(view.P);
    const Eigen::Matrix3d M_inv = view.P.leftCols<3>().inverse();
    for (const Eigen::Vector2d& x : view.points) {
      const double d = std::abs(l.dot(x.homogeneous()));
      sum += d;
      sum_sq += d * d;
      ++fit.endpoints;
      // The point of the 3D line closest to the viewing ray of x: minimise over (t, s)
      // |origin + t·direction − center − s·ray|.
      const Eigen::Vector3d ray = (M_inv * x.homogeneous()).normalized();
      const double c = direction.dot(ray);
      const Eigen::Vector3d w = origin - center;
      const double denom = 1.0 - c * c;
      if (denom < 1e-12) continue;  // the ray runs along the line: it fixes no extent
      const double t = (c * w.dot(ray) - w.dot(direction)) / denom;
      t_min = std::min(t_min, t);
      t_max = std::max(t_max, t);
    }
  }
  if (fit.endpoints > 0) {
    fit.mean_error_px = sum / fit.endpoints;
    fit.rms_error_px = std::sqrt(sum_sq / fit.endpoints);
  }
  if (t_min <= t_max) {
    fit.p1 = origin + t_min * direction;
    fit.p2 = origin + t_max * direction;
  } else {
    fit.p1 = fit.p2 = origin;
  }
  return fit;
}

}  // namespace model
}  // namespace plucker
