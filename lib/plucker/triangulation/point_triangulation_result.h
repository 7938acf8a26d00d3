#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plucker/types.h"

namespace plucker {

// One view of a point track. Pixel coordinates are those of P (plucker's COLMAP layer uses COLMAP's
// convention: origin at the upper-left corner of the image, first pixel centre at (0.5, 0.5)); the core
// does not care which convention P follows as long as `point` follows the same one. P is a general 3×4
// camera (any sign and scale, skew allowed). width/height give the scale f0 of Kanatani's scaled
// coordinates and the normalisation of the linear solve; if they are not positive, the observation's
// magnitude is used instead.
struct PointObservation {
  Matrix34d P = Matrix34d::Zero();
  double width = 0.0;
  double height = 0.0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  // Cheirality convention of this camera: +1 when P ∝ K[R | t] with det K > 0, so that a point is in
  // front iff sign(det M)·w > 0 (HZ §6.2.3; independent of P's sign and scale). −1 for cameras whose
  // image axes are mirrored with respect to the camera frame (det K < 0), as in the VGG sets, where
  // every correct point would otherwise read as behind. The data cannot tell the two apart.
  double depth_sign = 1.0;
  // Identity of the image the observation comes from; two observations of one track with the same
  // non-negative id are rejected (a track sees a 3D point at most once per image). −1: unknown.
  int image_id = -1;
};

// Outcome of triangulating one point track. Anything but kOk carries a message naming the view at
// fault (by its index in the input) or the reason.
enum class PointTriangulationStatus {
  kOk,            // `point` is valid and in front of every camera.
  kBehindCamera,  // `point` is the solution, but it lies behind the cameras flagged in `behind_camera`.
  kAtInfinity,    // the rays are parallel (X4 ≈ 0): `point_homogeneous` holds the direction.
  kDegenerate,    // the input does not determine a point (coincident centres, camera at infinity, ...).
  kFailed,        // invalid input (M < 2, NaN/Inf, repeated image) or the solver did not converge.
};

const char* ToString(PointTriangulationStatus status);

struct PointTriangulation {
  PointTriangulationStatus status = PointTriangulationStatus::kFailed;
  std::string message;
  // World point; valid for kOk and kBehindCamera.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  // Unit-norm homogeneous world point (also set for kAtInfinity).
  Eigen::Vector4d point_homogeneous = Eigen::Vector4d::Zero();
  // |ProjectPoint(P_k, point) − observation_k| in pixels, per view.
  std::vector<double> reprojection_errors;
  // Σ_k reprojection_errors[k]², pixels².
  double squared_error = 0.0;
  // The method's own objective on exit: Kanatani's E = Σ|x̃|² in scaled coordinates (trifocal,
  // two-view) or the ML cost in the same units (ml), or 0 (dlt). E·f0² = squared_error at convergence.
  double scaled_error = 0.0;
  // f0 used for the scaled coordinates (pixels).
  double f0 = 0.0;
  int iterations = 0;
  // Largest angle between two rays from the camera centres to `point`, radians.
  double triangulation_angle = 0.0;
  // Per view: the point has negative depth in that camera.
  std::vector<bool> behind_camera;

  bool ok() const { return status == PointTriangulationStatus::kOk; }
  // A point was computed (possibly behind a camera).
  bool has_point() const {
    return status == PointTriangulationStatus::kOk || status == PointTriangulationStatus::kBehindCamera;
  }
};

}  // namespace plucker
