#pragma once

// The image a line detector sees for one model image, and the way back from it to the model's pixels.
//
// Frames (all in plucker's pixel convention, first pixel centre (0.5, 0.5); pixel_convention.h):
//   original   the image file's pixels, width × height of the model camera;
//   model      the model's raw pixels = A · original (A from image_maps.txt, identity without one);
//              lines2D.txt stores these, distorted as the camera saw them;
//   pinhole    the camera's pinhole image: K · undistort(model) (plucker::model::ToPinholeImage),
//              where the images of straight 3D lines are straight;
//   canvas     what the detector sees: the pinhole frame scaled by s (≤ 1, --max-image-size) and
//              shifted so that it holds the whole undistorted image.
//
// Cameras without distortion (SIMPLE_PINHOLE, PINHOLE) are not resampled: the canvas is the original
// image itself (resized when s < 1), because an affine A keeps lines straight; a point of the canvas
// maps to the model by A · (x / sx, y / sy). Cameras with distortion get a cv::remap of the
// (resized) original: each canvas pixel samples the original at A⁻¹ · ImgFromCam(K⁻¹ · pinhole), the
// camera's own projection, so that ToModel is exactly the inverse of ToPinholeImage (tested to 1e-9 px).
// Canvas pixels with no image behind them — outside the original, or where the distortion polynomial
// folds back (ToPinholeImage(ToModel(p)) ≠ p, checked every 8 px) — are marked invalid (IsValid) and
// filled by replicating the border; detected segments are clipped to the valid part (ClipToValid).
// The canvas extends at most half the image size beyond each side of the camera's own frame: the
// parts of a fisheye image that unproject farther out are not searched.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/scene/camera.h"

namespace plucker::opencv {

class DetectionView {
 public:
  // `max_image_size` > 0 caps the longer side of the canvas' source (the camera's width or height)
  // at that many pixels: s = min(1, max_image_size / max(width, height)). `map` may be null.
  // The camera must have valid parameters and a non-zero size.
  DetectionView(const colmap::Camera& camera, const colmap::ImageMap* map, int max_image_size);

  bool resamples() const { return resamples_; }
  cv::Size canvas_size() const { return canvas_size_; }
  // Canvas pixels per pinhole pixel (the detection scale s).
  double scale() const { return scale_; }

  // The canvas from the original image (8-bit, one channel, the camera's width × height).
  cv::Mat Render(const cv::Mat& original) const;

  // A canvas point in the pinhole frame (full resolution) and in the model's raw pixels.
  Eigen::Vector2d ToPinhole(const Eigen::Vector2d& canvas) const;
  Eigen::Vector2d ToModel(const Eigen::Vector2d& canvas) const;

  // Whether the canvas shows the image at this point (always inside the canvas for undistorted ones).
  bool IsValid(const Eigen::Vector2d& canvas) const;
  // The longest part of the segment (a, b) on which IsValid holds, sampled every half pixel. False if
  // no sample is valid.
  bool ClipToValid(Eigen::Vector2d* a, Eigen::Vector2d* b) const;
  // Whether the canvas shows the image at this point, at least `margin_px` pixels of the original image
  // away from its edges.
  bool IsInterior(const Eigen::Vector2d& canvas, double margin_px) const;
  // A canvas point in the original image's pixels.
  Eigen::Vector2d ToOriginal(const Eigen::Vector2d& canvas) const;

 private:
  void BuildRemap();

  colmap::Camera camera_;
  Eigen::Matrix<double, 2, 3> model_from_original_ = Eigen::Matrix<double, 2, 3>::Identity();
  Eigen::Matrix3d K_inverse_ = Eigen::Matrix3d::Identity();
  bool resamples_ = false;
  double scale_ = 1.0;
  // The original resized by (source_scale_x_, source_scale_y_) before anything else (s, rounded to
  // whole pixels per axis).
  cv::Size source_size_;
  double source_scale_x_ = 1.0;
  double source_scale_y_ = 1.0;
  cv::Size canvas_size_;
  Eigen::Vector2d canvas_origin_ = Eigen::Vector2d::Zero();  // pinhole point of the canvas corner (0, 0)
  cv::Mat map_xy_, map_fraction_;                            // cv::remap maps (fixed point)
  cv::Mat valid_;                                            // CV_8U, 255 where the canvas shows the image
};

}  // namespace plucker::opencv
