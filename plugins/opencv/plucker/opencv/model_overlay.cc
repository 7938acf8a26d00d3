#include "plucker/opencv/model_overlay.h"

#include <opencv2/imgproc.hpp>

#include "plucker/opencv/pixel_convention.h"

namespace plucker::opencv {

namespace {

const cv::Scalar kObserved(60, 200, 60);
const cv::Scalar kReprojected(40, 40, 230);

// Model pixel → OpenCV drawing coordinates of the original image.
cv::Point2d ToImage(const colmap::ImageMap* map, const Eigen::Vector2d& x) {
  const cv::Point2f p = ToOpenCvPixel(map ? map->ModelToOriginal(x) : x);
  return {p.x, p.y};
}

// cv::line takes integer points; shift = 4 keeps 1/16-pixel precision.
constexpr int kShift = 4;
cv::Point Fixed(const cv::Point2d& p) {
  constexpr double kScale = 1 << kShift;
  return {cvRound(p.x * kScale), cvRound(p.y * kScale)};
}
void Line(cv::Mat* image, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& color, int thickness = 1) {
  cv::line(*image, Fixed(a), Fixed(b), color, thickness, cv::LINE_AA, kShift);
}

// splitmix64: a full-avalanche hash, so that ids 1, 2, 3 get unrelated hues.
uint64_t Mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

void DrawReprojectedLine(const colmap::Line3D& line, const colmap::Image& image, const colmap::Camera& camera,
                         const colmap::ImageMap* map, const cv::Scalar& color, cv::Mat* bgr) {
  // The 3D segment, sampled: under distortion its image is a curve.
  constexpr int kSamples = 24;
  cv::Point2d previous;
  bool have_previous = false;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = static_cast<double>(k) / kSamples;
    const Eigen::Vector3d X = (1.0 - t) * line.p1 + t * line.p2;
    const Eigen::Vector3d in_cam = image.cam_from_world * X;
    if (!(in_cam.z() > 0.0)) {
      have_previous = false;
      continue;
    }
    const cv::Point2d p = ToImage(map, camera.ImgFromCam(in_cam));
    if (have_previous) Line(bgr, previous, p, color);
    previous = p;
    have_previous = true;
  }
}

}  // namespace

cv::Scalar TrackColor(colmap::line3D_t line3D_id) {
  const uint64_t h = Mix(line3D_id);
  const cv::Mat hsv(1, 1, CV_8UC3,
                    cv::Scalar(static_cast<double>(h % 180), 200.0 + static_cast<double>((h >> 8) % 56),
                               220.0 + static_cast<double>((h >> 16) % 36)));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

OverlayStats DrawModelOverlay(const colmap::Reconstruction& model, colmap::image_t image_id,
                              const colmap::ImageMap* map, cv::Mat* bgr) {
  OverlayStats stats;
  const colmap::Image& image = model.images.at(image_id);
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  const auto begin = model.segments2D.lower_bound({image_id, 0});
  auto in_image = [&](auto it) { return it != model.segments2D.end() && it->first.first == image_id; };
  // Untracked first, so that tracks are drawn over them; then the reprojections under the segments.
  for (auto it = begin; in_image(it); ++it) {
    ++stats.segments;
    if (it->second.HasLine3D()) continue;
    // A dark halo keeps grey visible on grey images.
    Line(bgr, ToImage(map, it->second.p1), ToImage(map, it->second.p2), cv::Scalar(0, 0, 0), 3);
    Line(bgr, ToImage(map, it->second.p1), ToImage(map, it->second.p2), kUntrackedColor);
  }
  for (auto it = begin; in_image(it); ++it) {
    const auto line = model.lines3D.find(it->second.line3D_id);
    if (!it->second.HasLine3D() || line == model.lines3D.end()) continue;
    DrawReprojectedLine(line->second, image, camera, map, TrackColor(it->second.line3D_id), bgr);
    ++stats.lines;
  }
  for (auto it = begin; in_image(it); ++it) {
    const colmap::LineSegment2D& segment = it->second;
    if (!segment.HasLine3D()) continue;
    const cv::Scalar color = TrackColor(segment.line3D_id);
    const cv::Point2d a = ToImage(map, segment.p1), b = ToImage(map, segment.p2);
    Line(bgr, a, b, color, 2);
    cv::putText(*bgr, std::to_string(segment.line3D_id),
                cv::Point(cvRound((a.x + b.x) / 2 + 3), cvRound((a.y + b.y) / 2 - 3)), cv::FONT_HERSHEY_PLAIN, 0.9,
                color, 1, cv::LINE_AA);
    ++stats.tracked_segments;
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
