#include "plucker/pipeline/model_point_triangulation.h"

#include <algorithm>
#include <limits>

#include "plucker/pipeline/model_views.h"
#include "plucker/triangulation/point_two_view.h"

namespace plucker {
namespace pipeline {

namespace {

// The observation of `element` as a core view (pinhole image, see model_views.h).
PointObservation ViewOf(const colmap::Reconstruction& model, const colmap::TrackElement& element) {
  const colmap::Image& image = model.images.at(element.image_id);
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  PointObservation view;
  view.P = PinholeProjection(camera, image);
  view.width = static_cast<double>(camera.width);
  view.height = static_cast<double>(camera.height);
  view.point = ToPinholeImage(camera, image.points2D.at(element.point2D_idx).xy);
  view.image_id = static_cast<int>(element.image_id);
  return view;
}

// Reprojection error (pixels, full camera model) of `xyz` at a track element.
double ReprojectionError(const colmap::Reconstruction& model, const colmap::TrackElement& element,
                         const Eigen::Vector3d& xyz) {
  const colmap::Image& image = model.images.at(element.image_id);
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  return (camera.ImgFromCam(image.cam_from_world * xyz) - image.points2D[element.point2D_idx].xy).norm();
}

// One element per image: `chosen` holds the first element of each image in track order, or for the
// images in `preferred` the element given there.
std::vector<colmap::TrackElement> OnePerImage(const std::vector<colmap::TrackElement>& track,
                                              const std::map<colmap::image_t, colmap::TrackElement>& preferred) {
  std::vector<colmap::TrackElement> chosen;
  for (const colmap::TrackElement& element : track) {
    const bool seen = std::any_of(chosen.begin(), chosen.end(),
                                  [&](const colmap::TrackElement& c) { return c.image_id == element.image_id; });
    if (seen) continue;
    const auto it = preferred.find(element.image_id);
    chosen.push_back(it == preferred.end() ? element : it->second);
  }
  return chosen;
}

}  // namespace

ModelPointTriangulationReport TriangulateModelPoints(PointTriangulator triangulate, colmap::Reconstruction* model,
                                                     const std::function<void(int done, int total)>& progress) {
  ModelPointTriangulationReport report;
  report.tracks = static_cast<int>(model->points3D.size());
  const bool two_view = PointTriangulatorTakesExactlyTwoViews(triangulate);
  int best_pairs = 0;
  std::vector<colmap::point3D_t> removed;
  std::vector<PointObservation> views;
  int done = 0;
  for (auto& [id, point] : model->points3D) {
    if (progress && (++done % 1024 == 0 || done == report.tracks)) progress(done, report.tracks);
    // A track may see the point twice in one image (COLMAP keeps such tracks); the methods take one
    // observation per image. First the first of each image; then, for each repeated image, the one
    // closest to the point those give, and again if that changed the choice.
    std::vector<colmap::TrackElement> used = OnePerImage(point.track, {});
    const bool repeated = used.size() < point.track.size();
    auto solve = [&](const std::vector<colmap::TrackElement>& elements) {
      views.clear();
      for (const colmap::TrackElement& element : elements) views.push_back(ViewOf(*model, element));
      if (two_view && views.size() > 2) {
        const std::pair<int, int> pair = BestConditionedViewPair(views);
        views = {views[pair.first], views[pair.second]};
      }
      return triangulate(views);
    };
    PointTriangulation result = solve(used);
    if (repeated && result.has_point()) {
      std::map<colmap::image_t, colmap::TrackElement> closest;
      for (const colmap::TrackElement& element : point.track) {
        const auto it = closest.find(element.image_id);
        if (it == closest.end() || ReprojectionError(*model, element, result.point) <
                                       ReprojectionError(*model, it->second, result.point)) {
          closest[element.image_id] = element;
        }
      }
      const std::vector<colmap::TrackElement> better = OnePerImage(point.track, closest);
      if (!(better == used)) {
        used = better;
        result = solve(used);
      }
    }
    if (!result.ok()) {
      report.skipped.push_back("point " + std::to_string(id) + ": " + ToString(result.status) + ": " + result.message);
      removed.push_back(id);
      continue;
    }
    if (repeated) {
      std::string which;
      for (const colmap::TrackElement& element : used) {
        const auto count = std::count_if(point.track.begin(), point.track.end(),
                                         [&](const colmap::TrackElement& e) { return e.image_id == element.image_id; });
        if (count < 2) continue;
        which += (which.empty() ? "" : ", ") + std::string("image ") + std::to_string(element.image_id) + " keypoint " +
                 std::to_string(element.point2D_idx);
      }
      report.notes.push_back("point " + std::to_string(id) + ": its track sees some images more than once; "
                             "triangulated from one observation per image, the one closest to the point (" +
                             which + "); all observations stay in the track");
    }
    if (two_view && used.size() > 2) ++best_pairs;
    double sum = 0.0;
    for (const colmap::TrackElement& element : point.track) sum += ReprojectionError(*model, element, result.point);
    point.xyz = result.point;
    point.error = sum / static_cast<double>(point.track.size());
    ++report.triangulated;
  }
  if (best_pairs > 0) {
    report.notes.push_back("two-view: " + std::to_string(best_pairs) +
                           " points seen in 3 or more images were triangulated from their best-conditioned pair "
                           "of views (the largest angle between the rays); the other observations were not used");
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
