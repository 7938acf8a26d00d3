#include "plucker/pipeline/model_point_triangulation.h"

#include "plucker/pipeline/model_views.h"
#include "plucker/pipeline/parallel_for.h"

namespace plucker {
namespace pipeline {

namespace {

struct TrackResult {
  PointTriangulation triangulation;
  double mean_error_px = 0.0;
};

// One track: its views (pinhole image), the triangulation, and the mean reprojection error through the
// full camera model. Reads the model only.
TrackResult TriangulateTrack(PointTriangulator triangulate, const colmap::Reconstruction& model,
                             const ImageProjections& projections, const colmap::Point3D& point,
                             std::vector<PointObservation>* views) {
  TrackResult result;
  views->clear();
  for (const colmap::TrackElement& element : point.track) {
    const auto projection = projections.find(element.image_id);
    const auto image = model.images.find(element.image_id);
    if (projection == projections.end() || image == model.images.end() ||
        element.point2D_idx >= image->second.points2D.size()) {
      result.triangulation.status = PointTriangulationStatus::kFailed;
      result.triangulation.message = "track refers to a missing image, camera or keypoint (image " +
                                     std::to_string(element.image_id) + ")";
      return result;
    }
    const colmap::Camera& camera = *projection->second.camera;
    PointObservation view;
    view.P = projection->second.P;
    view.width = static_cast<double>(camera.width);
    view.height = static_cast<double>(camera.height);
    view.point = ToPinholeImage(camera, image->second.points2D[element.point2D_idx].xy);
    view.image_id = static_cast<int>(element.image_id);
    views->push_back(view);
  }
  result.triangulation = triangulate(*views);
  if (!result.triangulation.ok()) return result;
  double sum = 0.0;
  for (const colmap::TrackElement& element : point.track) {
    const ImageProjection& projection = projections.at(element.image_id);
    const Eigen::Vector3d in_cam = projection.R * result.triangulation.point + projection.t;
    sum += (projection.camera->ImgFromCam(in_cam) -
            model.images.at(element.image_id).points2D[element.point2D_idx].xy)
               .norm();
  }
  result.mean_error_px = sum / static_cast<double>(point.track.size());
  return result;
}

}  // namespace

ModelPointTriangulationReport TriangulateModelPoints(PointTriangulator triangulate, colmap::Reconstruction* model,
                                                     const std::function<void(int done, int total)>& progress,
                                                     int num_threads) {
  ModelPointTriangulationReport report;
  report.tracks = static_cast<int>(model->points3D.size());
  const ImageProjections projections = MakeImageProjections(*model);
  std::vector<colmap::point3D_t> ids;
  std::vector<colmap::Point3D*> points;
  ids.reserve(model->points3D.size());
  points.reserve(model->points3D.size());
  for (auto& [id, point] : model->points3D) {
    ids.push_back(id);
    points.push_back(&point);
  }
  std::vector<TrackResult> results(points.size());
  ParallelFor(
      static_cast<int>(points.size()), num_threads,
      [&](int i) {
        thread_local std::vector<PointObservation> views;
        results[i] = TriangulateTrack(triangulate, *model, projections, *points[i], &views);
      },
      progress);

  // Applied in id order, on this thread.
  std::vector<colmap::point3D_t> removed;
  for (size_t i = 0; i < points.size(); ++i) {
    colmap::Point3D& point = *points[i];
    const PointTriangulation& result = results[i].triangulation;
    if (!result.ok()) {
      report.skipped.push_back("point " + std::to_string(ids[i]) + ": " + ToString(result.status) + ": " +
                               result.message);
      removed.push_back(ids[i]);
      continue;
    }
    point.xyz = result.point;
    point.error = results[i].mean_error_px;
    ++report.triangulated;
  }
  for (colmap::point3D_t id : removed) {
    for (const colmap::TrackElement& element : model->points3D.at(id).track) {
      const auto image = model->images.find(element.image_id);
      if (image != model->images.end() && element.point2D_idx < image->second.points2D.size()) {
        image->second.points2D[element.point2D_idx].point3D_id = colmap::kInvalidPoint3DId;
      }
    }
    model->points3D.erase(id);
  }
  return report;
}

}  // namespace pipeline
}  // namespace plucker
