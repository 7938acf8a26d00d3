#include "plucker/model/model_point_triangulation.h"

#include <algorithm>
#include <unordered_set>

#include "plucker/base/parallel_for.h"
#include "plucker/model/model_views.h"
#include "plucker/triangulation/point_two_view.h"

namespace plucker {
namespace model {

namespace {

struct TrackResult {
  PointTriangulation triangulation;
  double mean_error_px = 0.0;
  bool best_pair = false;  // a two-view method on a track of three or more images
  std::string note;        // the track sees an image twice: which observations were used
};

// The observation of `element` as a core view (pinhole image, see model_views.h). The element must be
// valid (checked by TriangulateTrack).
PointObservation ViewOf(const colmap::Reconstruction& model, const ImageProjections& projections,
                        const colmap::TrackElement& element) {
  const ImageProjection& projection = projections.at(element.image_id);
  const colmap::Camera& camera = *projection.camera;
  PointObservation view;
  view.P = projection.P;
  view.width = static_cast<double>(camera.width);
  view.height = static_cast<double>(camera.height);
  view.point = ToPinholeImage(camera, model.images.at(element.image_id).points2D[element.point2D_idx].xy);
  view.image_id = static_cast<int>(element.image_id);
  return view;
}

// Reprojection error (pixels, full camera model) of `xyz` at a track element.
double ReprojectionError(const colmap::Reconstruction& model, const ImageProjections& projections,
                         const colmap::TrackElement& element, const Eigen::Vector3d& xyz) {
  const ImageProjection& projection = projections.at(element.image_id);
  return (projection.camera->ImgFromCam(projection.R * xyz + projection.t) -
          model.images.at(element.image_id).points2D[element.point2D_idx].xy)
      .norm();
}

// True if two elements of the track name the same image. O(M log M).
bool SeesAnImageTwice(const std::vector<colmap::TrackElement>& track) {
  thread_local std::vector<colmap::image_t> ids;
  ids.clear();
  for (const colmap::TrackElement& element : track) ids.push_back(element.image_id);
  std::sort(ids.begin(), ids.end());
  return std::adjacent_find(ids.begin(), ids.end()) != ids.end();
}

// One element per image, in track order: the first element of each image, or for the images in
// `preferred` the element given there.
std::vector<colmap::TrackElement> OnePerImage(const std::vector<colmap::TrackElement>& track,
                                              const std::map<colmap::image_t, colmap::TrackElement>& preferred) {
  std::vector<colmap::TrackElement> chosen;
  std::unordered_set<colmap::image_t> seen;
  for (const colmap::TrackElement& element : track) {
    if (!seen.insert(element.image_id).second) continue;
    const auto it = preferred.find(element.image_id);
    chosen.push_back(it == preferred.end() ? element : it->second);
  }
  return chosen;
}

// One track: its views (pinhole image), the triangulation, and the mean reprojection error through the
// full camera model over every observation of the track. Reads the model only.
// A track may see the point twice in one image (COLMAP keeps such tracks); the methods take one
// observation per image: first the first of each image, then, for each repeated image, the one closest
// to the point those give (once more if that changed the choice). A two-view method on three or more
// views gets the best-conditioned pair.
TrackResult TriangulateTrack(PointTriangulator triangulate, bool two_view, const colmap::Reconstruction& model,
                             const ImageProjections& projections, colmap::point3D_t id, const colmap::Point3D& point,
                             std::vector<PointObservation>* views) {
  TrackResult result;
  for (const colmap::TrackElement& element : point.track) {
    const auto projection = projections.find(element.image_id);
    const auto image = model.images.find(element.image_id);
    if (projection == projections.end() || image == model.images.end() ||
        element.point2D_idx >= image->second.points2D.size()) {
      result.triangulation.status = PointTriangulationStatus::kFailed;
      result.triangulation.message =
          "track refers to a missing image, camera or keypoint (image " + std::to_string(element.image_id) + ")";
      return result;
    }
  }
  auto solve = [&](const std::vector<colmap::TrackElement>& elements) {
    views->clear();
    for (const colmap::TrackElement& element : elements) views->push_back(ViewOf(model, projections, element));
    if (two_view && views->size() > 2) {
      const std::pair<int, int> pair = BestConditionedViewPair(*views);
      const PointObservation first = (*views)[pair.first], second = (*views)[pair.second];
      *views = {first, second};
    }
    return triangulate(*views);
  };

  const bool repeated = SeesAnImageTwice(point.track);
  std::vector<colmap::TrackElement> used;
  if (repeated) used = OnePerImage(point.track, {});
  const std::vector<colmap::TrackElement>& elements = repeated ? used : point.track;
  result.triangulation = solve(elements);
  if (repeated && result.triangulation.has_point()) {
    std::map<colmap::image_t, colmap::TrackElement> closest;
    for (const colmap::TrackElement& element : point.track) {
      const auto it = closest.find(element.image_id);
      if (it == closest.end() || ReprojectionError(model, projections, element, result.triangulation.point) <
                                     ReprojectionError(model, projections, it->second, result.triangulation.point)) {
        closest[element.image_id] = element;
      }
    }
    std::vector<colmap::TrackElement> better = OnePerImage(point.track, closest);
    if (!(better == used)) {
      used = std::move(better);
      result.triangulation = solve(used);
    }
  }
  if (!result.triangulation.ok()) return result;
  if (repeated) {
    std::string which;
    for (const colmap::TrackElement& element : used) {
      const auto count = std::count_if(point.track.begin(), point.track.end(),
                                       [&](const colmap::TrackElement& e) { return e.image_id == element.image_id; });
      if (count < 2) continue;
      which += (which.empty() ? "" : ", ") + std::string("image ") + std::to_string(element.image_id) + " keypoint " +
               std::to_string(element.point2D_idx);
    }
    result.note = "point " + std::to_string(id) +
                  ": its track sees some images more than once; triangulated from one observation per image, the "
                  "one closest to the point (" +
                  which + "); all observations stay in the track";
  }
  result.best_pair = two_view && elements.size() > 2;
  double sum = 0.0;
  for (const colmap::TrackElement& element : point.track) {
    sum += ReprojectionError(model, projections, element, result.triangulation.point);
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
  const bool two_view = PointTriangulatorTakesExactlyTwoViews(triangulate);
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
        results[i] = TriangulateTrack(triangulate, two_view, *model, projections, ids[i], *points[i], &views);
      },
      progress);

  // Applied in id order, on this thread.
  std::vector<colmap::point3D_t> removed;
  int best_pairs = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    colmap::Point3D& point = *points[i];
    TrackResult& track = results[i];
    const PointTriangulation& result = track.triangulation;
    if (!result.ok()) {
      report.skipped.push_back("point " + std::to_string(ids[i]) + ": " + ToString(result.status) + ": " +
                               result.message);
      removed.push_back(ids[i]);
      continue;
    }
    if (!track.note.empty()) report.notes.push_back(std::move(track.note));
    if (track.best_pair) ++best_pairs;
    point.xyz = result.point;
    point.error = track.mean_error_px;
    ++report.triangulated;
  }
  if (best_pairs > 0) {
    report.notes.push_back("two-view: " + std::to_string(best_pairs) +
                           " points seen in 3 or more images were triangulated from their best-conditioned pair "
                           "of views (the largest angle between the rays); the other observations were not used");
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

}  // namespace model
}  // namespace plucker
