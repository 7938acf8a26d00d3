#include "plucker/matching/matching_view.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "plucker/base/upper_median.h"
#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/model/model_views.h"

namespace plucker {
namespace matching {

namespace {

constexpr double kIndexAngleBinRad = 2.0 * 3.14159265358979323846 / 180.0;

std::string ImageName(colmap::image_t id) { return "image " + std::to_string(id); }

// Per view, the depth range of its 3D points (MatchingView::min_depth, max_depth; when
// depth_range_factor > 0) and their median reprojection error (point_error_px).
void SetPointDepthsAndErrors(const colmap::Reconstruction& model, const std::map<colmap::image_t, size_t>& slot,
                             const LineMatchingOptions& options, std::vector<MatchingView>* views) {
  std::vector<std::vector<double>> depths(views->size()), errors(views->size());
  for (const auto& [id, point] : model.points3D) {
    if (!point.xyz.allFinite()) continue;
    for (const colmap::TrackElement& element : point.track) {
      const auto found = slot.find(element.image_id);
      if (found == slot.end()) continue;
      const MatchingView& view = (*views)[found->second];
      const double depth = view.Depth(point.xyz);
      depths[found->second].push_back(depth);
      const colmap::Image& image = model.images.at(element.image_id);
      if (depth <= 0.0 || element.point2D_idx >= image.points2D.size()) continue;
      const Eigen::Vector2d observed =
          model::ToPinholeImage(model.cameras.at(image.camera_id), image.points2D[element.point2D_idx].xy);
      const double error = (view.Project(point.xyz) - observed).norm();
      if (std::isfinite(error)) errors[found->second].push_back(error);
    }
  }
  for (size_t v = 0; v < views->size(); ++v) {
    std::vector<double>& e = errors[v];
    if (e.size() >= 10) (*views)[v].point_error_px = UpperMedian(e);
    if (!(options.depth_range_factor > 0.0)) continue;
    std::vector<double>& d = depths[v];
    d.erase(std::remove_if(d.begin(), d.end(), [](double z) { return !(z > 0.0); }), d.end());
    if (d.size() < 10) continue;  // too few points to say where the scene is
    // The 2nd and 98th percentiles, so that a few stray points do not widen the range.
    const size_t lo = d.size() / 50, hi = d.size() - 1 - d.size() / 50;
    std::nth_element(d.begin(), d.begin() + lo, d.end());
    const double near = d[lo];
    std::nth_element(d.begin(), d.begin() + hi, d.end());
    const double far = d[hi];
    (*views)[v].min_depth = near / options.depth_range_factor;
    (*views)[v].max_depth = far * options.depth_range_factor;
  }
}

}  // namespace

bool BuildMatchingViews(const colmap::Reconstruction& model, const colmap::LineDescriptors* descriptors,
                        const LineMatchingOptions& options, std::vector<MatchingView>* views, std::string* error) {
  views->clear();
  if (descriptors) {
    const Status status = colmap::CheckLineDescriptors(model, *descriptors);
    if (!status.ok()) {
      *error = "the descriptors do not match lines2D: " + status.message();
      return false;
    }
  }
  std::map<colmap::image_t, size_t> slot;
  for (const auto& [image_id, image] : model.images) {
    const auto camera = model.cameras.find(image.camera_id);
    if (camera == model.cameras.end()) {
      *error =
          ImageName(image_id) + " names camera " + std::to_string(image.camera_id) + ", which the model does not hold";
      return false;
    }
    if (!camera->second.HasValidParams() || camera->second.width == 0 || camera->second.height == 0) {
      *error = "camera " + std::to_string(image.camera_id) + " (of " + ImageName(image_id) +
               ") has invalid parameters or no image size";
      return false;
    }
    MatchingView view;
    view.image_id = image_id;
    view.K = camera->second.CalibrationMatrix();
    view.R = image.cam_from_world.RotationMatrix();
    view.t = image.cam_from_world.translation;
    view.P = model::PinholeProjection(camera->second, image);
    view.center = image.ProjectionCenter();
    view.width = static_cast<double>(camera->second.width);
    view.height = static_cast<double>(camera->second.height);
    if (!view.P.allFinite() || !view.center.allFinite() || std::abs(view.K.determinant()) < 1e-12) {
      *error = ImageName(image_id) + " has a non-finite pose or a singular calibration";
      return false;
    }
    slot[image_id] = views->size();
    views->push_back(std::move(view));
  }
  for (const auto& [key, segment] : model.segments2D) {
    const auto found = slot.find(key.first);
    if (found == slot.end()) continue;  // the readers and ValidateReconstruction refuse this already
    MatchingView& view = (*views)[found->second];
    const colmap::Camera& camera = model.cameras.at(model.images.at(key.first).camera_id);
    if (!segment.p1.allFinite() || !segment.p2.allFinite()) {
      *error = "segment " + std::to_string(key.second) + " of " + ImageName(key.first) + " has a non-finite endpoint";
      return false;
    }
    const Eigen::Vector2d x1 = model::ToPinholeImage(camera, segment.p1);
    const Eigen::Vector2d x2 = model::ToPinholeImage(camera, segment.p2);
    const double length = (x2 - x1).norm();
    if (!(length >= options.min_segment_length_px) || !std::isfinite(length)) continue;
    MatchingSegment s = MakeMatchingSegment(view, key.second, x1, x2);
    if (descriptors) s.descriptor = &descriptors->at(key.first).at(key.second);
    view.segments.push_back(s);
  }
  SetPointDepthsAndErrors(model, slot, options, views);
  for (MatchingView& view : *views) IndexMatchingView(&view);
  return true;
}

MatchingSegment MakeMatchingSegment(const MatchingView& view, colmap::segment_t segment_id, const Eigen::Vector2d& x1,
                                    const Eigen::Vector2d& x2) {
  MatchingSegment s;
  s.segment_id = segment_id;
  s.x1 = x1;
  s.x2 = x2;
  s.length = (s.x2 - s.x1).norm();
  s.direction = (s.x2 - s.x1) / s.length;
  s.line = s.x1.homogeneous().cross(s.x2.homogeneous());
  s.line /= s.line.head<2>().norm();
  s.plane = view.P.transpose() * s.line;
  s.plane /= s.plane.head<3>().norm();
  const Eigen::Matrix3d ray_from_pixel = view.R.transpose() * view.K.inverse();
  s.ray1 = ray_from_pixel * s.x1.homogeneous();
  s.ray2 = ray_from_pixel * s.x2.homogeneous();
  return s;
}

void IndexMatchingView(MatchingView* view) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> endpoints;
  endpoints.reserve(view->segments.size());
  for (const MatchingSegment& s : view->segments) endpoints.emplace_back(s.x1, s.x2);
  view->index = ImageSegmentIndex(endpoints, Eigen::Vector2d(view->width / 2.0, view->height / 2.0), kIndexAngleBinRad);
}

Eigen::Matrix3d FundamentalMatrix(const MatchingView& from, const MatchingView& to) {
  const Eigen::Matrix3d R = to.R * from.R.transpose();
  const Eigen::Vector3d t = to.t - R * from.t;
  return to.K.inverse().transpose() * Skew(t) * R * from.K.inverse();
}

}  // namespace matching
}  // namespace plucker
