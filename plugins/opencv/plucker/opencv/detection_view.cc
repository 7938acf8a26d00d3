#include "plucker/opencv/detection_view.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/model/model_views.h"

namespace plucker::opencv {
namespace {

// A pixel "has the image behind it" when the camera's projection and plucker's unprojection agree
// there to this many pinhole pixels (they agree to ~1e-12 where the model is invertible).
constexpr double kRoundTripTolerancePx = 1e-3;
// The canvas is never larger than this multiple of the camera's image per side (fisheye borders can
// unproject very far out).
constexpr double kMaxCanvasExtent = 2.0;
// Spacing of the grid on which the round trip is checked, in canvas pixels.
constexpr int kGridPx = 8;

bool IsUndistortedModel(int model_id) {
  return model_id == colmap::SimplePinholeCameraModel::kModelId || model_id == colmap::PinholeCameraModel::kModelId;
}

}  // namespace

DetectionView::DetectionView(const colmap::Camera& camera, const colmap::ImageMap* map, int max_image_size)
    : camera_(camera) {
  if (map != nullptr) model_from_original_ = map->model_from_original;
  const double width = static_cast<double>(camera.width);
  const double height = static_cast<double>(camera.height);
  if (max_image_size > 0) scale_ = std::min(1.0, max_image_size / std::max(width, height));
  source_size_ = cv::Size(std::max(1, static_cast<int>(std::lround(width * scale_))),
                          std::max(1, static_cast<int>(std::lround(height * scale_))));
  source_scale_x_ = source_size_.width / width;
  source_scale_y_ = source_size_.height / height;
  resamples_ = !IsUndistortedModel(camera.model_id);
  if (!resamples_) {
    canvas_size_ = source_size_;
    return;
  }
  K_inverse_ = camera.CalibrationMatrix().inverse();
  // The canvas holds the pinhole image of the whole original: the bounding box of its border,
  // unprojected by plucker's exact unprojection.
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min, x_max = -x_min, y_max = -x_min;
  constexpr int kBorderSamples = 2000;
  for (int k = 0; k <= kBorderSamples; ++k) {
    const double t = static_cast<double>(k) / kBorderSamples;
    for (const Eigen::Vector2d& raw : {Eigen::Vector2d(t * width, 0.0), Eigen::Vector2d(t * width, height),
                                       Eigen::Vector2d(0.0, t * height), Eigen::Vector2d(width, t * height)}) {
      const Eigen::Vector2d p = model::ToPinholeImage(camera, raw);
      if (!p.allFinite()) continue;
      x_min = std::min(x_min, p.x());
      x_max = std::max(x_max, p.x());
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
    }
  }
  const double slack_x = 0.5 * (kMaxCanvasExtent - 1.0) * width, slack_y = 0.5 * (kMaxCanvasExtent - 1.0) * height;
  x_min = std::floor(std::max(x_min, -slack_x));
  y_min = std::floor(std::max(y_min, -slack_y));
  x_max = std::ceil(std::min(x_max, width + slack_x));
  y_max = std::ceil(std::min(y_max, height + slack_y));
  if (!(x_max > x_min && y_max > y_min)) {  // nothing finite: fall back to the camera's own frame
    x_min = y_min = 0.0;
    x_max = width;
    y_max = height;
  }
  canvas_origin_ = Eigen::Vector2d(x_min, y_min);
  canvas_size_ = cv::Size(std::max(1, static_cast<int>(std::ceil((x_max - x_min) * scale_))),
                          std::max(1, static_cast<int>(std::ceil((y_max - y_min) * scale_))));
  BuildRemap();
}

void DetectionView::BuildRemap() {
  const Eigen::Matrix2d original_from_model = model_from_original_.leftCols<2>().inverse();
  const Eigen::Vector2d offset = model_from_original_.col(2);
  const double width = static_cast<double>(camera_.width);
  const double height = static_cast<double>(camera_.height);
  auto inside = [&](const Eigen::Vector2d& raw) {
    return raw.allFinite() && raw.x() >= 0.0 && raw.x() <= width && raw.y() >= 0.0 && raw.y() <= height;
  };
  // Where the projection is single-valued (no fold-back of the distortion polynomial), checked by the
  // round trip on a grid every kGridPx canvas pixels (unprojection is an iterative solve, up to ~8 µs
  // per point for the fisheye models); a pixel is valid when all four nodes of its cell are.
  const int grid_cols = canvas_size_.width / kGridPx + 2, grid_rows = canvas_size_.height / kGridPx + 2;
  cv::Mat single_valued(grid_rows, grid_cols, CV_8U);
  cv::parallel_for_(cv::Range(0, grid_rows), [&](const cv::Range& rows) {
    for (int gy = rows.start; gy < rows.end; ++gy) {
      for (int gx = 0; gx < grid_cols; ++gx) {
        const Eigen::Vector2d canvas(gx * kGridPx, gy * kGridPx);
        const Eigen::Vector2d raw = ToModel(canvas);
        const bool ok =
            raw.allFinite() && (model::ToPinholeImage(camera_, raw) - ToPinhole(canvas)).norm() < kRoundTripTolerancePx;
        single_valued.at<uchar>(gy, gx) = ok ? 1 : 0;
      }
    }
  });
  cv::Mat map(canvas_size_, CV_32FC2);
  valid_.create(canvas_size_, CV_8U);
  cv::parallel_for_(cv::Range(0, canvas_size_.height), [&](const cv::Range& rows) {
    for (int row = rows.start; row < rows.end; ++row) {
      cv::Vec2f* out = map.ptr<cv::Vec2f>(row);
      uchar* valid = valid_.ptr<uchar>(row);
      const int gy = row / kGridPx;
      for (int col = 0; col < canvas_size_.width; ++col) {
        const Eigen::Vector2d raw = ToModel(Eigen::Vector2d(col + 0.5, row + 0.5));
        const int gx = col / kGridPx;
        const bool cell_ok = single_valued.at<uchar>(gy, gx) && single_valued.at<uchar>(gy, gx + 1) &&
                             single_valued.at<uchar>(gy + 1, gx) && single_valued.at<uchar>(gy + 1, gx + 1);
        valid[col] = inside(raw) && cell_ok ? 255 : 0;
        Eigen::Vector2d original = original_from_model * (raw - offset);
        if (!original.allFinite()) original.setConstant(-1e6);  // replicated border
        out[col] = cv::Vec2f(static_cast<float>(original.x() * source_scale_x_ - 0.5),
                             static_cast<float>(original.y() * source_scale_y_ - 0.5));
      }
    }
  });
  // Fixed point: 1/32 px interpolation steps (≤ 0.016 px), 6 bytes per pixel instead of 8.
  cv::convertMaps(map, cv::noArray(), map_xy_, map_fraction_, CV_16SC2);
  // Pixels next to the edge of the image interpolate with the replicated fill.
  cv::erode(valid_, valid_, cv::Mat());
}

cv::Mat DetectionView::Render(const cv::Mat& original) const {
  cv::Mat source = original;
  if (source.size() != source_size_) cv::resize(original, source, source_size_, 0.0, 0.0, cv::INTER_AREA);
  if (!resamples_) return source;
  cv::Mat canvas;
  cv::remap(source, canvas, map_xy_, map_fraction_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return canvas;
}

Eigen::Vector2d DetectionView::ToPinhole(const Eigen::Vector2d& canvas) const {
  if (!resamples_) return ToModel(canvas);
  return canvas_origin_ + canvas / scale_;
}

Eigen::Vector2d DetectionView::ToModel(const Eigen::Vector2d& canvas) const {
  if (!resamples_) {
    const Eigen::Vector2d original(canvas.x() / source_scale_x_, canvas.y() / source_scale_y_);
    return model_from_original_.leftCols<2>() * original + model_from_original_.col(2);
  }
  return camera_.ImgFromCam(K_inverse_ * ToPinhole(canvas).homogeneous());
}

bool DetectionView::IsValid(const Eigen::Vector2d& canvas) const {
  if (!(canvas.x() >= 0.0 && canvas.y() >= 0.0 && canvas.x() < canvas_size_.width &&
        canvas.y() < canvas_size_.height)) {
    return false;
  }
  if (!resamples_) return true;
  return valid_.at<uchar>(static_cast<int>(canvas.y()), static_cast<int>(canvas.x())) != 0;
}

Eigen::Vector2d DetectionView::ToOriginal(const Eigen::Vector2d& canvas) const {
  if (!resamples_) return {canvas.x() / source_scale_x_, canvas.y() / source_scale_y_};
  return model_from_original_.leftCols<2>().inverse() * (ToModel(canvas) - model_from_original_.col(2));
}

bool DetectionView::IsInterior(const Eigen::Vector2d& canvas, double margin_px) const {
  if (!IsValid(canvas)) return false;
  const Eigen::Vector2d original = ToOriginal(canvas);
  return original.x() >= margin_px && original.y() >= margin_px &&
         original.x() <= static_cast<double>(camera_.width) - margin_px &&
         original.y() <= static_cast<double>(camera_.height) - margin_px;
}

bool DetectionView::ClipToValid(Eigen::Vector2d* a, Eigen::Vector2d* b) const {
  constexpr double kStepPx = 0.5;
  const int steps = std::max(1, static_cast<int>(std::ceil((*b - *a).norm() / kStepPx)));
  int best_start = -1, best_end = -1, run_start = -1;
  for (int k = 0; k <= steps; ++k) {
    const bool valid = IsValid(*a + (*b - *a) * (static_cast<double>(k) / steps));
    if (valid && run_start < 0) run_start = k;
    if (run_start >= 0 && (!valid || k == steps)) {
      const int run_end = valid ? k : k - 1;
      if (best_start < 0 || run_end - run_start > best_end - best_start) {
        best_start = run_start;
        best_end = run_end;
      }
      run_start = -1;
    }
  }
  if (best_start < 0) return false;
  if (best_start == 0 && best_end == steps) return true;
  const Eigen::Vector2d from = *a, direction = *b - *a;
  *a = from + direction * (static_cast<double>(best_start) / steps);
  *b = from + direction * (static_cast<double>(best_end) / steps);
  return true;
}

}  // namespace plucker::opencv
