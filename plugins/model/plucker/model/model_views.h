#pragma once

#include <Eigen/Core>
#include <string>
#include <unordered_map>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/triangulation/algebraic_line_problem.h"
#include "plucker/types.h"

namespace plucker {
namespace model {

// The bridge from a COLMAP model to the core's projective-camera world.
//
// Lens distortion: the core triangulates with 3×4 matrices, so every observation is first mapped to
// the camera's *pinhole image* — undistorted with the model's CamFromImg and re-projected with the
// model's own pinhole part K (Camera::CalibrationMatrix) — and P = K·[R | t]. For pinhole models this is
// the identity on pixels. Line residuals and errors are measured in that pinhole image, in pixels.

// P = K·[R | t] of an image (K the pinhole part of its camera, [R | t] its cam_from_world).
Matrix34d PinholeProjection(const colmap::Camera& camera, const colmap::Image& image);

// A pixel of the (possibly distorted) image mapped to the pinhole image.
Eigen::Vector2d ToPinholeImage(const colmap::Camera& camera, const Eigen::Vector2d& pixel);

// Per image, computed once for a model: its pinhole projection P, cam_from_world as R and t, and its
// camera (pointing into the model, which must outlive the map and keep its cameras). The model-level
// loops look these up instead of rebuilding P and R for every observation.
struct ImageProjection {
  Matrix34d P;
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  const colmap::Camera* camera = nullptr;
};
using ImageProjections = std::unordered_map<colmap::image_t, ImageProjection>;
// Images whose camera is missing are left out (callers report them).
ImageProjections MakeImageProjections(const colmap::Reconstruction& model);

// The views of a 3D line's track as core observations (segment endpoints in the pinhole image).
// Returns false with a message naming the line, image or segment if the track references something the
// model does not hold.
bool LineTrackObservations(const colmap::Reconstruction& model, const colmap::Line3D& line,
                           std::vector<LineObservation>* views, std::string* error);
// The same with the projections computed once (MakeImageProjections).
bool LineTrackObservations(const colmap::Reconstruction& model, const ImageProjections& projections,
                           const colmap::Line3D& line, std::vector<LineObservation>* views, std::string* error);

// Mean perpendicular distance (pixels, pinhole image) of the track's segment endpoints to the projected
// line, and the 3D extent of the observations along the line (p1, p2: the points of the line closest
// to the viewing rays of the extreme endpoints).
struct LineFit {
  double mean_error_px = 0.0;
  double rms_error_px = 0.0;
  int endpoints = 0;
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();
};
LineFit FitLineToTrack(const std::vector<LineObservation>& views, const PluckerLine& line);

}  // namespace model
}  // namespace plucker
