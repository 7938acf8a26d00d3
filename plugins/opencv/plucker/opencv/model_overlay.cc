#include "plucker/opencv/model_overlay.h"

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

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

}  // namespace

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

namespace {

constexpr int kLabelFont = cv::FONT_HERSHEY_PLAIN;
constexpr double kLabelScale = 0.9;

// Writes `id` beside segment a–b at the first of a few places that overlaps no rectangle of `placed`
// and lies inside the image; false (nothing written) when none does.
bool PlaceLabel(const cv::Point2d& a, const cv::Point2d& b, colmap::line3D_t id, cv::Mat* bgr,
                std::vector<cv::Rect>* placed) {
  const std::string text = std::to_string(id);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kLabelFont, kLabelScale, 1, &baseline);
  const cv::Rect image(0, 0, bgr->cols, bgr->rows);
  for (const double t : {0.5, 0.25, 0.75}) {
    const cv::Point2d at = a + t * (b - a);
    for (const int side : {-1, 1}) {  // above, then below
      const cv::Point origin(cvRound(at.x + 3), cvRound(side < 0 ? at.y - 4 : at.y + 4 + size.height));
      const cv::Rect box(origin.x - 1, origin.y - size.height - 1, size.width + 2, size.height + baseline + 2);
      if ((box & image) != box) continue;
      bool free = true;
      for (const cv::Rect& other : *placed) free &= (box & other).area() == 0;
      if (!free) continue;
      // A dark outline keeps the colour legible on bright image content.
      cv::putText(*bgr, text, origin, kLabelFont, kLabelScale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
      cv::putText(*bgr, text, origin, kLabelFont, kLabelScale, TrackColor(id), 1, cv::LINE_AA);
      placed->push_back(box);
      return true;
    }
  }
  return false;
}

}  // namespace

cv::Mat WithOverlayLegend(const cv::Mat& overlay, int* band_height) {
  // One entry per mark: its sample, drawn in a swatch, and what it is. Entries run left to right and
  // wrap onto as many rows as the image's width needs.
  struct Entry {
    std::function<void(cv::Mat*, cv::Point, cv::Point)> draw;
    std::string text;
  };
  const cv::Scalar track = TrackColor(7);
  const std::vector<Entry> entries = {
      {[&](cv::Mat* m, cv::Point a, cv::Point b) { cv::line(*m, a, b, track, 2, cv::LINE_AA); },
       "segment of line track N (N beside it, one colour per track)"},
      {[&](cv::Mat* m, cv::Point a, cv::Point b) { cv::line(*m, a, b, track, 1, cv::LINE_AA); },
       "3D line N reprojected"},
      {[](cv::Mat* m, cv::Point a, cv::Point b) { cv::line(*m, a, b, kUntrackedColor, 2, cv::LINE_AA); },
       "segment in no track"},
      {[](cv::Mat* m, cv::Point a, cv::Point) { cv::circle(*m, a + cv::Point(6, 0), 3, kObserved, 1, cv::LINE_AA); },
       "keypoint of a 3D point"},
      {[](cv::Mat* m, cv::Point a, cv::Point) {
         cv::drawMarker(*m, a + cv::Point(6, 0), kReprojected, cv::MARKER_CROSS, 6, 1, cv::LINE_AA);
       },
       "3D point reprojected"},
  };
  const double font = std::max(0.4, overlay.cols / 2000.0);
  int baseline = 0;
  const int text_height = cv::getTextSize("N", cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline).height;
  const int row = text_height + baseline + 10, swatch = 3 * text_height, margin = 8;
  // Layout: each entry's left edge and row.
  std::vector<cv::Point> places;
  int x = margin, rows = 1;
  for (const Entry& entry : entries) {
    const int width = swatch + 6 + cv::getTextSize(entry.text, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline).width;
    if (x + width > overlay.cols - margin && x > margin) x = margin, ++rows;
    places.push_back({x, rows - 1});
    x += width + 2 * text_height;
  }
  const int band = rows * row + margin;
  cv::Mat out(overlay.rows + band, overlay.cols, overlay.type(), cv::Scalar(24, 24, 24));
  overlay.copyTo(out(cv::Rect(0, 0, overlay.cols, overlay.rows)));
  for (size_t k = 0; k < entries.size(); ++k) {
    const int y = overlay.rows + margin / 2 + places[k].y * row + row / 2;  // the row's middle
    entries[k].draw(&out, {places[k].x, y}, {places[k].x + swatch, y});
    cv::putText(out, entries[k].text, {places[k].x + swatch + 6, y + text_height / 2}, cv::FONT_HERSHEY_SIMPLEX, font,
                cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
  }
  if (band_height) *band_height = band;
  return out;
}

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
    Line(bgr, ToImage(map, it->second.p1), ToImage(map, it->second.p2), cv::Scalar(0, 0, 0), 4);
    Line(bgr, ToImage(map, it->second.p1), ToImage(map, it->second.p2), kUntrackedColor, 2);
  }
  for (auto it = begin; in_image(it); ++it) {
    const auto line = model.lines3D.find(it->second.line3D_id);
    if (!it->second.HasLine3D() || line == model.lines3D.end()) continue;
    DrawReprojectedLine(line->second, image, camera, map, TrackColor(it->second.line3D_id), bgr);
    ++stats.lines;
  }
  // Tracked segments, then their labels: longest segments first, each where it overlaps no other.
  std::vector<std::pair<cv::Point2d, cv::Point2d>> tracked;
  std::vector<colmap::line3D_t> ids;
  for (auto it = begin; in_image(it); ++it) {
    const colmap::LineSegment2D& segment = it->second;
    if (!segment.HasLine3D()) continue;
    const cv::Point2d a = ToImage(map, segment.p1), b = ToImage(map, segment.p2);
    Line(bgr, a, b, TrackColor(segment.line3D_id), 2);
    tracked.push_back({a, b});
    ids.push_back(segment.line3D_id);
    ++stats.tracked_segments;
  }
  std::vector<size_t> order(tracked.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto length = [&](size_t i) { return cv::norm(tracked[i].second - tracked[i].first); };
  std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return length(i) > length(j); });
  for (size_t i : order) {
    if (!PlaceLabel(tracked[i].first, tracked[i].second, ids[i], bgr, &stats.labels)) ++stats.labels_left_out;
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
