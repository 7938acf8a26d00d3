#include "plucker/opencv/model_overlay.h"

#include <opencv2/imgproc.hpp>

namespace plucker::opencv {

namespace {

const cv::Scalar kObserved(60, 200, 60);
const cv::Scalar kReprojected(40, 40, 230);

cv::Point2d ToImage(const colmap::ImageMap* map, const Eigen::Vector2d& x) {
  const Eigen::Vector2d y = map ? map->ModelToOriginal(x) : x;
  return {y.x(), y.y()};
}

// cv::line takes integer points; shift = 4 keeps 1/16-pixel precision.
void Line(cv::Mat* image, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& color) {
  constexpr int kShift = 4;
  constexpr double kScale = 1 << kShift;
  cv::line(*image, cv::Point(cvRound(a.x * kScale), cvRound(a.y * kScale)),
           cv::Point(cvRound(b.x * kScale), cvRound(b.y * kScale)), color, 1, cv::LINE_AA, kShift);
}

}  // namespace

OverlayStats DrawModelOverlay(const colmap::Reconstruction& model, colmap::image_t image_id,
                              const colmap::ImageMap* map, cv::Mat* bgr) {
  OverlayStats stats;
  const colmap::Image& image = model.images.at(image_id);
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  for (auto it = model.segments2D.lower_bound({image_id, 0});
       it != model.segments2D.end() && it->first.first == image_id; ++it) {
    const colmap::LineSegment2D& segment = it->second;
    Line(bgr, ToImage(map, segment.p1), ToImage(map, segment.p2), kObserved);
    ++stats.segments;
    const auto line = model.lines3D.find(segment.line3D_id);
    if (line == model.lines3D.end()) continue;
    // The 3D segment, sampled: under distortion its image is a curve.
    constexpr int kSamples = 24;
    cv::Point2d previous;
    bool have_previous = false;
    for (int k = 0; k <= kSamples; ++k) {
      const double t = static_cast<double>(k) / kSamples;
      const Eigen::Vector3d X = (1.0 - t) * line->second.p1 + t * line->second.p2;
      const Eigen::Vector3d in_cam = image.cam_from_world * X;
      if (!(in_cam.z() > 0.0)) {
        have_previous = false;
        continue;
      }
      const cv::Point2d p = ToImage(map, camera.ImgFromCam(in_cam));
      if (have_previous) Line(bgr, previous, p, kReprojected);
      previous = p;
      have_previous = true;
    }
    ++stats.lines;
  }
  for (const colmap::Point2D& keypoint : image.points2D) {
    const auto point = model.points3D.find(keypoint.point3D_id);
    if (point == model.points3D.end()) continue;
    const cv::Point2d observed = ToImage(map, keypoint.xy);
    cv::circle(*bgr, cv::Point(cvRound(observed.x), cvRound(observed.y)), 3, kObserved, 1, cv::LINE_AA);
    const Eigen::Vector3d in_cam = image.cam_from_world * point->second.xyz;
    if (!(in_cam.z() > 0.0)) continue;
    const cv::Point2d p = ToImage(map, camera.ImgFromCam(in_cam));
    cv::drawMarker(*bgr, cv::Point(cvRound(p.x), cvRound(p.y)), kReprojected, cv::MARKER_CROSS, 6, 1, cv::LINE_AA);
    ++stats.points;
  }
  return stats;
}

}  // namespace plucker::opencv
