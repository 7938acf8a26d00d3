#include "plucker/pipeline/model_point_triangulation.h"

#include "plucker/pipeline/model_views.h"

namespace plucker {
namespace pipeline {

ModelPointTriangulationReport TriangulateModelPoints(PointTriangulator triangulate, colmap::Reconstruction* model,
                                                     const std::function<void(int done, int total)>& progress) {
  ModelPointTriangulationReport report;
  report.tracks = static_cast<int>(model->points3D.size());
  std::vector<colmap::point3D_t> removed;
  std::vector<PointObservation> views;
  int done = 0;
  for (auto& [id, point] : model->points3D) {
    if (progress && (++done % 1024 == 0 || done == report.tracks)) progress(done, report.tracks);
    views.clear();
    for (const colmap::TrackElement& element : point.track) {
      const colmap::Image& image = model->images.at(element.image_id);
      const colmap::Camera& camera = model->cameras.at(image.camera_id);
      PointObservation view;
      view.P = PinholeProjection(camera, image);
      view.width = static_cast<double>(camera.width);
      view.height = static_cast<double>(camera.height);
      view.point = ToPinholeImage(camera, image.points2D.at(element.point2D_idx).xy);
      view.image_id = static_cast<int>(element.image_id);
      views.push_back(view);
    }
    const PointTriangulation result = triangulate(views);
    if (!result.ok()) {
      report.skipped.push_back("point " + std::to_string(id) + ": " + ToString(result.status) + ": " + result.message);
      removed.push_back(id);
      continue;
    }
    double sum = 0.0;
    for (const colmap::TrackElement& element : point.track) {
      const colmap::Image& image = model->images.at(element.image_id);
      const colmap::Camera& camera = model->cameras.at(image.camera_id);
      sum += (camera.ImgFromCam(image.cam_from_world * result.point) - image.points2D[element.point2D_idx].xy).norm();
    }
    point.xyz = result.point;
    point.error = sum / static_cast<double>(point.track.size());
    ++report.triangulated;
  }
  for (colmap::point3D_t id : removed) {
    for (const colmap::TrackElement& element : model->points3D.at(id).track) {
      model->images.at(element.image_id).points2D.at(element.point2D_idx).point3D_id = colmap::kInvalidPoint3DId;
    }
    model->points3D.erase(id);
  }
  return report;
}

}  // namespace pipeline
}  // namespace plucker
