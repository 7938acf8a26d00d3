#include "plucker/opencv/lbd_descriptors.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/line_descriptor.hpp>

#include "plucker/opencv/pixel_convention.h"

namespace plucker::opencv {
namespace {

namespace ld = cv::line_descriptor;

// BinaryDescriptor counts lines in a `short`.
constexpr size_t kMaxKeyLinesPerCall = 8192;
constexpr int kMaxImageSide = 32767;

// Bilinear intensity at a plucker-convention point, clamped to the image.
double Intensity(const cv::Mat& gray, const Eigen::Vector2d& p) {
  const double x = std::clamp(p.x() - 0.5, 0.0, gray.cols - 1.0);
  const double y = std::clamp(p.y() - 0.5, 0.0, gray.rows - 1.0);
  const int x0 = std::min(static_cast<int>(x), gray.cols - 1), y0 = std::min(static_cast<int>(y), gray.rows - 1);
  const int x1 = std::min(x0 + 1, gray.cols - 1), y1 = std::min(y0 + 1, gray.rows - 1);
  const double fx = x - x0, fy = y - y0;
  const auto at = [&](int r, int c) { return static_cast<double>(gray.at<uchar>(r, c)); };
  return (1 - fy) * ((1 - fx) * at(y0, x0) + fx * at(y0, x1)) + fy * ((1 - fx) * at(y1, x0) + fx * at(y1, x1));
}

ld::KeyLine MakeKeyLine(const ImageSegment& segment, int index, const cv::Size& size) {
  const cv::Point2f start = ToOpenCvPixel(segment.p1), end = ToOpenCvPixel(segment.p2);
  const double length = segment.Length();
  ld::KeyLine kl;
  kl.class_id = index;
  kl.octave = 0;
  kl.angle = static_cast<float>(std::atan2(end.y - start.y, end.x - start.x));
  kl.startPointX = kl.sPointInOctaveX = start.x;
  kl.startPointY = kl.sPointInOctaveY = start.y;
  kl.endPointX = kl.ePointInOctaveX = end.x;
  kl.endPointY = kl.ePointInOctaveY = end.y;
  kl.pt = cv::Point2f(0.5f * (start.x + end.x), 0.5f * (start.y + end.y));
  kl.lineLength = static_cast<float>(length);
  // The length of LBD's support region along the line, in pixels.
  kl.numOfPixels = std::max(1, static_cast<int>(std::lround(length)));
  kl.response = static_cast<float>(length / std::max(size.width, size.height));
  kl.size = static_cast<float>(std::abs((end.x - start.x) * (end.y - start.y)));
  return kl;
}

}  // namespace

void OrientSegment(const cv::Mat& gray, ImageSegment* segment) {
  const Eigen::Vector2d along = segment->p2 - segment->p1;
  const double length = along.norm();
  if (!(length > 0.0)) return;
  // LBD's "clockwise orthogonal" of the direction: on screen (y down), the right-hand side.
  const Eigen::Vector2d right = Eigen::Vector2d(-along.y(), along.x()) / length;
  constexpr double kOffsetPx = 1.5;
  const int samples = std::max(2, static_cast<int>(std::ceil(length)));
  double contrast = 0.0;
  for (int k = 0; k < samples; ++k) {
    const Eigen::Vector2d p = segment->p1 + along * ((k + 0.5) / samples);
    contrast += Intensity(gray, p + kOffsetPx * right) - Intensity(gray, p - kOffsetPx * right);
  }
  if (contrast < 0.0) std::swap(segment->p1, segment->p2);
}

bool ComputeLbdDescriptors(const cv::Mat& gray, const std::vector<ImageSegment>& segments,
                           std::vector<colmap::LineDescriptor>* descriptors, std::string* error) {
  descriptors->assign(segments.size(), colmap::LineDescriptor{});
  if (segments.empty()) return true;  // compute() prints an error on an empty list
  if (gray.type() != CV_8UC1 || gray.cols > kMaxImageSide || gray.rows > kMaxImageSide) {
    *error = "LBD needs an 8-bit one-channel image of at most 32767 px per side";
    return false;
  }
  try {
    // compute() keeps per-call state in the object: one per call, so that threads never share one.
    cv::Ptr<ld::BinaryDescriptor> lbd = ld::BinaryDescriptor::createBinaryDescriptor();
    for (size_t begin = 0; begin < segments.size(); begin += kMaxKeyLinesPerCall) {
      const size_t end = std::min(segments.size(), begin + kMaxKeyLinesPerCall);
      std::vector<ld::KeyLine> keylines;
      keylines.reserve(end - begin);
      for (size_t i = begin; i < end; ++i)
        keylines.push_back(MakeKeyLine(segments[i], static_cast<int>(i - begin), gray.size()));
      cv::Mat rows;
      lbd->compute(gray, keylines, rows);
      if (rows.rows != static_cast<int>(end - begin) || rows.cols != 32 || rows.type() != CV_8UC1 ||
          keylines.size() != end - begin) {
        *error =
            "LBD returned " + std::to_string(rows.rows) + " descriptors for " + std::to_string(end - begin) + " lines";
        return false;
      }
      for (size_t k = 0; k < keylines.size(); ++k) {
        if (keylines[k].class_id != static_cast<int>(k)) {
          *error = "LBD reordered its lines";
          return false;
        }
        std::memcpy((*descriptors)[begin + k].data(), rows.ptr<uchar>(static_cast<int>(k)), 32);
      }
    }
  } catch (const cv::Exception& e) {
    *error = std::string("LBD failed: ") + e.what();
    return false;
  }
  return true;
}

}  // namespace plucker::opencv
