#include "plucker/opencv/track_overlay.h"

#include <string>

#include <opencv2/imgproc.hpp>

#include "plucker/opencv/model_overlay.h"
#include "plucker/opencv/pixel_convention.h"

namespace plucker::opencv {

namespace {

cv::Point ToDrawing(const colmap::ImageMap* map, const Eigen::Vector2d& x) {
  const cv::Point2f p = ToOpenCvPixel(map ? map->ModelToOriginal(x) : x);
  return {cvRound(p.x), cvRound(p.y)};
}

}  // namespace

TrackOverlayStats DrawTrackOverlay(const colmap::Reconstruction& model, colmap::line3D_t line3D_id,
                                   colmap::image_t image_id, const colmap::ImageMap* map, cv::Mat* bgr) {
  TrackOverlayStats stats;
  const colmap::Image& image = model.images.at(image_id);
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  const cv::Scalar color = TrackColor(line3D_id);
  const auto begin = model.segments2D.lower_bound({image_id, 0});
  auto in_image = [&](auto it) { return it != model.segments2D.end() && it->first.first == image_id; };
  for (auto it = begin; in_image(it); ++it) {
    ++stats.segments;
    cv::line(*bgr, ToDrawing(map, it->second.p1), ToDrawing(map, it->second.p2), kUntrackedColor, 1, cv::LINE_AA);
  }
  const auto line = model.lines3D.find(line3D_id);
  if (line != model.lines3D.end()) {
    DrawReprojectedLine(line->second, image, camera, map, color, bgr);
    stats.line_drawn = true;
  }
  for (auto it = begin; in_image(it); ++it) {
    const colmap::LineSegment2D& segment = it->second;
    if (segment.line3D_id != line3D_id) continue;
    const cv::Point a = ToDrawing(map, segment.p1), b = ToDrawing(map, segment.p2);
    cv::line(*bgr, a, b, color, 3, cv::LINE_AA);
    // The SEGMENT_ID beside the member's middle, on a dark box so that it reads on any image.
    const std::string text = std::to_string(segment.segment_id);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_PLAIN, 0.9, 1, &baseline);
    const cv::Point at((a.x + b.x) / 2 + 4, (a.y + b.y) / 2 - 4);
    cv::rectangle(*bgr, at + cv::Point(-1, baseline), at + cv::Point(size.width + 1, -size.height - 1),
                  cv::Scalar(0, 0, 0), cv::FILLED);
    cv::putText(*bgr, text, at, cv::FONT_HERSHEY_PLAIN, 0.9, color, 1, cv::LINE_AA);
    ++stats.members;
  }
  return stats;
}

}  // namespace plucker::opencv
