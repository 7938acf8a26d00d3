#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/line_comparison.h"

namespace plucker {
namespace evaluation {

// How far an estimate's cameras are from a reference's: what a bundle adjuster is judged by.
//
// Images are paired by NAME (model_correspondence.h), never by id. The estimate is first mapped into the
// reference's frame by a similarity X_ref = s·R·X_est + t (model_alignment.h; the identity when none
// was applied). Under it an estimated camera centre C moves to s·R·C + t, and an estimated rotation
// cam_from_world R_cw (which maps estimate-world directions into the camera) becomes R_cw·Rᵀ (it then
// maps reference-world directions). Per image:
//   center_error  |s·R·C_est + t − C_ref|, multiplied by `scale` (the evaluation frame's scale:
//                 1 in the world frame, model_evaluation.h), so in the units of the chosen frame;
//   rotation_deg  the angle of the relative rotation R_cw_ref · (R_cw_est·Rᵀ)ᵀ, degrees, in [0, 180].
// A reference of cameras and poses only (no points, no lines) is enough.
struct CameraComparison {
  std::string name;
  colmap::image_t reference_id = 0;
  colmap::image_t estimate_id = 0;
  double center_error = 0.0;
  double rotation_deg = 0.0;
};

struct CameraEvaluation {
  std::vector<CameraComparison> images;  // in the reference's IMAGE_ID order
  Summary center;                        // RMS and median of center_error
  Summary rotation_deg;                  // RMS and median of rotation_deg
  double max_center = 0.0;
  double max_rotation_deg = 0.0;
};

// `reference_from_estimate` is a similarity (a scaled rotation in its upper-left block, non-zero scale).
CameraEvaluation CompareCameras(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                                const Eigen::Matrix4d& reference_from_estimate, double scale = 1.0);

}  // namespace evaluation
}  // namespace plucker
