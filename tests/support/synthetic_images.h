#pragma once

// Shared by the plucker_opencv tests: images rendered with exactly known edges, in plucker's pixel
// convention (pixel (c, r) covers [c, c+1) × [r, r+1); its centre is (c + 0.5, r + 0.5)).

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <opencv2/core.hpp>
#include <vector>

namespace plucker::opencv::testing {

// The (width + 1) × (height + 1) pixel corners of an image, row by row, each taken by a map `at` to
// the point where a scene is evaluated (the identity when `at` is empty). Computed once, it serves every
// region rendered through the same map (RenderRegionThrough).
struct PixelCorners {
  int width = 0, height = 0;
  bool identity = true;
  std::vector<Eigen::Vector2d> points;
  const Eigen::Vector2d& at(int c, int r) const { return points[static_cast<size_t>(r) * (width + 1) + c]; }
};

inline PixelCorners MapPixelCorners(int width, int height,
                                    const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& at = {}) {
  PixelCorners corners{width, height, !at, {}};
  corners.points.reserve(static_cast<size_t>(width + 1) * (height + 1));
  for (int r = 0; r <= height; ++r) {
    for (int c = 0; c <= width; ++c) corners.points.push_back(at ? at(Eigen::Vector2d(c, r)) : Eigen::Vector2d(c, r));
  }
  return corners;
}

// An 8-bit image whose pixel values are the area-weighted mean of `inside` over each pixel
// (supersampled `samples` × `samples`): `dark` where false, `bright` where true. The pixel corners
// give the points where `inside` is evaluated, so that a scene defined in one frame can be rendered
// through a camera's distortion: a sample inside a pixel is interpolated bilinearly between its
// mapped corners (smooth maps only: ~1e-4 px for lens distortion).
//
// Only pixels near a boundary are supersampled: those within one pixel of a pixel whose four corners
// disagree; every other pixel takes its corners' value. That is exact (equal to supersampling every
// pixel, tests/opencv/synthetic_images_test.cc) for regions whose parts and gaps are wider than a few
// pixels and whose boundaries bend little within a pixel — half-planes, rectangles, lens-distorted
// edges — and it is what keeps the detection tests affordable under the sanitizers, where rendering
// every pixel at 64 samples took most of each test's 30–90 s (each test is its own process).
inline cv::Mat RenderRegionThrough(const PixelCorners& corners,
                                   const std::function<bool(const Eigen::Vector2d&)>& inside, int samples = 8,
                                   int dark = 50, int bright = 200, bool supersample_every_pixel = false) {
  const int width = corners.width, height = corners.height;
  const size_t stride = static_cast<size_t>(width) + 1;
  std::vector<char> corner_inside(corners.points.size());
  for (size_t i = 0; i < corners.points.size(); ++i) corner_inside[i] = inside(corners.points[i]);
  auto mixed = [&](int c, int r) {  // the pixel's corners disagree (out-of-image pixels do not)
    if (c < 0 || r < 0 || c >= width || r >= height) return false;
    const char a = corner_inside[r * stride + c];
    return a != corner_inside[r * stride + c + 1] || a != corner_inside[(r + 1) * stride + c] ||
           a != corner_inside[(r + 1) * stride + c + 1];
  };
  auto near_boundary = [&](int c, int r) {
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (mixed(c + dc, r + dr)) return true;
      }
    }
    return false;
  };
  auto coverage = [&](int c, int r) {
    int hits = 0;
    for (int sy = 0; sy < samples; ++sy) {
      for (int sx = 0; sx < samples; ++sx) {
        const double fx = (sx + 0.5) / samples, fy = (sy + 0.5) / samples;
        const Eigen::Vector2d p =
            corners.identity ? Eigen::Vector2d(c + fx, r + fy)
                             : Eigen::Vector2d((1 - fy) * ((1 - fx) * corners.at(c, r) + fx * corners.at(c + 1, r)) +
                                               fy * ((1 - fx) * corners.at(c, r + 1) + fx * corners.at(c + 1, r + 1)));
        if (inside(p)) ++hits;
      }
    }
    return static_cast<double>(hits) / (samples * samples);
  };
  cv::Mat image(height, width, CV_8U);
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const double f =
          supersample_every_pixel || near_boundary(c, r) ? coverage(c, r) : (corner_inside[r * stride + c] ? 1.0 : 0.0);
      image.at<uchar>(r, c) = static_cast<uchar>(std::lround(dark + (bright - dark) * f));
    }
  }
  return image;
}

// RenderRegionThrough with the corners of a `width` × `height` image taken by `at` (the identity by
// default).
inline cv::Mat RenderRegion(int width, int height, const std::function<bool(const Eigen::Vector2d&)>& inside,
                            int samples = 8, int dark = 50, int bright = 200,
                            const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& at = {},
                            bool supersample_every_pixel = false) {
  return RenderRegionThrough(MapPixelCorners(width, height, at), inside, samples, dark, bright,
                             supersample_every_pixel);
}

// An axis-parallel rectangle [x0, x1] × [y0, y1] of a scene (in the frame PixelCorners map to), drawn
// at `level` over whatever lies under it.
struct GreyRectangle {
  double x0, y0, x1, y1;
  int level;
};

// Rectangles drawn one over the other on `background`, by coverage through `corners` (each a binary
// render of RenderRegionThrough, added as its step from the level before): the scenes of the detection
// tests, whose edges are known exactly in the scene's frame.
inline cv::Mat RenderGreyRectanglesThrough(const PixelCorners& corners, const std::vector<GreyRectangle>& rectangles,
                                           int background = 30) {
  cv::Mat sum(corners.height, corners.width, CV_32F, cv::Scalar(background));
  int previous = background;
  for (const GreyRectangle& r : rectangles) {
    const cv::Mat inside = RenderRegionThrough(
        corners, [&](const Eigen::Vector2d& p) { return p.x() > r.x0 && p.x() < r.x1 && p.y() > r.y0 && p.y() < r.y1; },
        8, 0, 255);
    cv::Mat step;
    inside.convertTo(step, CV_32F, (r.level - previous) / 255.0);
    sum += step;
    previous = r.level;
  }
  cv::Mat image;
  sum.convertTo(image, CV_8U);
  return image;
}

// The position of the edge crossed by row `row` of `image` between columns `from` and `to`: the
// centroid of the absolute intensity differences between neighbouring pixels (the difference of
// pixels c and c + 1 sits at their shared border, x = c + 1 in plucker's convention). Unbiased for a
// symmetric blur of the edge.
inline double EdgeColumn(const cv::Mat& image, int row, int from, int to) {
  double sum = 0.0, weighted = 0.0;
  for (int c = from; c < to; ++c) {
    const double d = std::abs(static_cast<double>(image.at<uchar>(row, c + 1)) - image.at<uchar>(row, c));
    sum += d;
    weighted += d * (c + 1);
  }
  return weighted / sum;
}

// The half-plane n·(x − centre) > offset, n = (cos θ, sin θ), bright on that side.
inline cv::Mat RenderHalfPlane(int width, int height, double angle_rad, double offset,
                               bool bright_on_normal_side = true) {
  const Eigen::Vector2d n(std::cos(angle_rad), std::sin(angle_rad));
  const Eigen::Vector2d centre(width / 2.0, height / 2.0);
  return RenderRegion(width, height,
                      [&](const Eigen::Vector2d& p) { return (n.dot(p - centre) > offset) == bright_on_normal_side; });
}

// An axis-parallel rectangle [x0, x1] × [y0, y1], bright inside.
inline cv::Mat RenderRectangle(int width, int height, double x0, double y0, double x1, double y1,
                               const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& at = {}) {
  return RenderRegion(
      width, height, [&](const Eigen::Vector2d& p) { return p.x() > x0 && p.x() < x1 && p.y() > y0 && p.y() < y1; }, 8,
      50, 200, at);
}

// Distance from p to the infinite line through a and b.
inline double DistanceToLine(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  const Eigen::Vector2d v = p - a;
  return std::abs(v.x() * d.y() - v.y() * d.x());
}

}  // namespace plucker::opencv::testing
