#include "plucker/opencv/line_detectors.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "plucker/opencv/pixel_convention.h"

namespace plucker::opencv {
namespace {

// Detectors that report OpenCV pixel coordinates of the image they were given.
std::vector<ImageSegment> FromOpenCv(const std::vector<cv::Vec4f>& lines) {
  std::vector<ImageSegment> segments;
  segments.reserve(lines.size());
  for (const cv::Vec4f& l : lines) segments.push_back({FromOpenCvPixel(l[0], l[1]), FromOpenCvPixel(l[2], l[3])});
  return segments;
}

std::vector<ImageSegment> DetectLsd(const cv::Mat& gray) {
  // LSD works on a copy resized by kScale (its authors' default, a Gaussian subsampling against
  // aliasing and noise) and divides the coordinates it finds there by kScale. In OpenCV's convention
  // that division is not the inverse of the resize (pixel_convention.h): a point at x in the copy is
  // at (x + 0.5)/kScale − 0.5 in the image, not x/kScale. So LSD's output is off by
  // 0.5/kScale − 0.5 = 0.125 px towards the origin, and plucker's point is LSD's + 0.5/kScale (tested:
  // without this the synthetic edges come back 0.125 px off).
  constexpr double kScale = 0.8;
  cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD, kScale);
  std::vector<cv::Vec4f> lines;
  lsd->detect(gray, lines);
  std::vector<ImageSegment> segments;
  segments.reserve(lines.size());
  const Eigen::Vector2d shift = Eigen::Vector2d::Constant(0.5 / kScale);
  for (const cv::Vec4f& l : lines) {
    segments.push_back({Eigen::Vector2d(l[0], l[1]) + shift, Eigen::Vector2d(l[2], l[3]) + shift});
  }
  return segments;
}

std::vector<ImageSegment> DetectFld(const cv::Mat& gray) {
  // OpenCV's defaults: length threshold 10 px, Canny 50/50, aperture 3, no merging.
  cv::Ptr<cv::ximgproc::FastLineDetector> fld = cv::ximgproc::createFastLineDetector();
  std::vector<cv::Vec4f> lines;
  fld->detect(gray, lines);
  return FromOpenCv(lines);
}

std::vector<ImageSegment> DetectEdlines(const cv::Mat& gray) {
  // OpenCV's defaults (Prewitt gradient, threshold 20, NFA validation, minimum length from the image
  // size and at least 9 px, line fit error 1 px) but one, chosen on VGG's model house
  // (line_detectors.h): no joining of collinear pieces. OpenCV joins pieces of an edge chain whose ends
  // are up to 6 px apart into one segment, longer but less accurate.
  cv::Ptr<cv::ximgproc::EdgeDrawing> ed = cv::ximgproc::createEdgeDrawing();
  ed->params.MaxDistanceBetweenTwoLines = 0.0;
  ed->detectEdges(gray);
  std::vector<cv::Vec4f> lines;
  ed->detectLines(lines);
  return FromOpenCv(lines);
}

}  // namespace

const std::vector<LineDetectorInfo>& LineDetectors() {
  static const std::vector<LineDetectorInfo> kDetectors = {
      {"lsd", "LSD (OpenCV imgproc), sub-pixel", &DetectLsd},
      {"fld", "Fast Line Detector (OpenCV ximgproc), pixel-accurate", &DetectFld},
      {"edlines", "EDLines / EdgeDrawing (OpenCV ximgproc)", &DetectEdlines},
  };
  return kDetectors;
}

const LineDetectorInfo* FindLineDetector(const std::string& name) {
  for (const LineDetectorInfo& detector : LineDetectors()) {
    if (name == detector.name) return &detector;
  }
  return nullptr;
}

std::string LineDetectorNames() {
  std::string names;
  for (const LineDetectorInfo& detector : LineDetectors())
    names += (names.empty() ? "" : "|") + std::string(detector.name);
  return names;
}

}  // namespace plucker::opencv
