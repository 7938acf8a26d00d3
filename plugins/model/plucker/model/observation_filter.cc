#include "plucker/model/observation_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "plucker/geometry/projective_camera.h"
#include "plucker/model/model_views.h"

namespace plucker {
namespace model {

namespace {

constexpr double kMadToSigma = 1.4826;

// σ̂ and the threshold of one kind, from its residuals.
void Threshold(const ObservationFilterOptions& options, std::vector<double> residuals,
               ObservationFilterKindReport* kind) {
  kind->observations = static_cast<int>(residuals.size());
  if (residuals.empty()) return;
  const auto middle = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), middle, residuals.end());
  kind->sigma_px = kMadToSigma * *middle;
  kind->threshold_px = std::max(options.min_threshold_px, options.sigma_multiple * kind->sigma_px);
}

int DistinctImages(const std::vector<colmap::TrackElement>& track) {
  std::set<colmap::image_t> images;
  for (const colmap::TrackElement& e : track) images.insert(e.image_id);
  return static_cast<int>(images.size());
}
int DistinctImages(const std::vector<colmap::LineTrackElement>& track) {
  std::set<colmap::image_t> images;
  for (const colmap::LineTrackElement& e : track) images.insert(e.image_id);
  return static_cast<int>(images.size());
}

// Reprojection distance of one point observation; infinity behind the camera (an outlier by any rule).
double PointResidual(const ImageProjections& projections, const colmap::Reconstruction& model,
                     const colmap::Point3D& point, const colmap::TrackElement& element) {
  const auto projection = projections.find(element.image_id);
  const auto image = model.images.find(element.image_id);
  if (projection == projections.end() || image == model.images.end() ||
      element.point2D_idx >= image->second.points2D.size()) {
    return 0.0;  // the model checks refuse such tracks before any refinement; nothing to judge here
  }
  const Eigen::Vector3d in_cam = projection->second.R * point.xyz + projection->second.t;
  if (!(in_cam.z() > 0.0)) return std::numeric_limits<double>::infinity();
  return (projection->second.camera->ImgFromCam(in_cam) - image->second.points2D[element.point2D_idx].xy).norm();
}

// The larger endpoint distance of one segment to its line's projection (pinhole image).
double SegmentResidual(const ImageProjections& projections, const colmap::Reconstruction& model,
                       const colmap::Line3D& line, const colmap::LineTrackElement& element) {
  const auto projection = projections.find(element.image_id);
  const auto segment = model.segments2D.find({element.image_id, element.segment_id});
  if (projection == projections.end() || segment == model.segments2D.end()) return 0.0;
  Eigen::Vector3d l = ProjectLine(projection->second.P, line.line);
  const double norm = l.head<2>().norm();
  if (!(norm > 0.0)) return std::numeric_limits<double>::infinity();  // the line passes through the centre
  l /= norm;
  const colmap::Camera& camera = *projection->second.camera;
  const double d1 = std::abs(l.dot(ToPinholeImage(camera, segment->second.p1).homogeneous()));
  const double d2 = std::abs(l.dot(ToPinholeImage(camera, segment->second.p2).homogeneous()));
  return std::max(d1, d2);
}

void FilterPoints(const ObservationFilterOptions& options, const ImageProjections& projections,
                  colmap::Reconstruction* model, ObservationFilterKindReport* report) {
  std::vector<double> residuals;
  for (const auto& [id, point] : model->points3D) {
    for (const colmap::TrackElement& e : point.track) residuals.push_back(PointResidual(projections, *model, point, e));
  }
  Threshold(options, residuals, report);
  auto unassign = [&](const colmap::TrackElement& e) {
    colmap::Image& image = model->images.at(e.image_id);
    if (e.point2D_idx < image.points2D.size()) image.points2D[e.point2D_idx].point3D_id = colmap::kInvalidPoint3DId;
  };
  for (auto it = model->points3D.begin(); it != model->points3D.end();) {
    colmap::Point3D& point = it->second;
    std::vector<colmap::TrackElement> kept;
    for (const colmap::TrackElement& e : point.track) {
      if (PointResidual(projections, *model, point, e) > report->threshold_px) {
        unassign(e);
        ++report->observations_removed;
      } else {
        kept.push_back(e);
      }
    }
    point.track = std::move(kept);
    if (DistinctImages(point.track) < 2) {
      for (const colmap::TrackElement& e : point.track) unassign(e);
      ++report->tracks_removed;
      it = model->points3D.erase(it);
    } else {
      ++it;
    }
  }
}

void FilterLines(const ObservationFilterOptions& options, const ImageProjections& projections,
                 colmap::Reconstruction* model, ObservationFilterKindReport* report) {
  std::vector<double> residuals;
  for (const auto& [id, line] : model->lines3D) {
    for (const colmap::LineTrackElement& e : line.track) {
      residuals.push_back(SegmentResidual(projections, *model, line, e));
    }
  }
  Threshold(options, residuals, report);
  auto unassign = [&](const colmap::LineTrackElement& e) {
    const auto segment = model->segments2D.find({e.image_id, e.segment_id});
    if (segment != model->segments2D.end()) segment->second.line3D_id = colmap::kInvalidLine3DId;
  };
  for (auto it = model->lines3D.begin(); it != model->lines3D.end();) {
    colmap::Line3D& line = it->second;
    std::vector<colmap::LineTrackElement> kept;
    for (const colmap::LineTrackElement& e : line.track) {
      if (SegmentResidual(projections, *model, line, e) > report->threshold_px) {
        unassign(e);
        ++report->observations_removed;
      } else {
        kept.push_back(e);
      }
    }
    line.track = std::move(kept);
    if (DistinctImages(line.track) < 2) {
      for (const colmap::LineTrackElement& e : line.track) unassign(e);
      ++report->tracks_removed;
      it = model->lines3D.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace

ObservationFilterReport FilterObservations(const ObservationFilterOptions& options, colmap::Reconstruction* model) {
  ObservationFilterReport report;
  const ImageProjections projections = MakeImageProjections(*model);
  FilterPoints(options, projections, model, &report.points);
  FilterLines(options, projections, model, &report.lines);
  return report;
}

}  // namespace model
}  // namespace plucker
