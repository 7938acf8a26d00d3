#pragma once

#include <Eigen/Core>
#include <string>

#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace evaluation {

// The similarity that brings an estimated model into its reference's frame before the two are
// compared. A reconstruction is only defined up to a similarity (the gauge), so comparing two of them
// first fixes it by least squares (Umeyama 1991) on correspondences (model_correspondence.h):
//   kCameras  the camera centres of the images both models have (by image NAME; at least 3, not all at
//             one point). With shared, exact poses this is the identity to rounding.
//   kPoints   the 3D points both models have (by POINT3D_ID, when the ids name the same observations;
//             at least 3, not all at one point). Least
//             squares, not robust: badly constrained points pull on it as much as good ones.
//   kNone     the identity: the estimate is taken to be in the reference's frame already.
// The result maps estimate coordinates to reference coordinates: X_ref = s·R·X_est + t.
enum class AlignmentMethod { kCameras, kPoints, kNone };

// "cameras", "points", "none" (the --align values). False for anything else.
bool ParseAlignmentMethod(const std::string& name, AlignmentMethod* method);
const char* AlignmentMethodName(AlignmentMethod method);

struct Alignment {
  AlignmentMethod method = AlignmentMethod::kNone;
  bool applied = false;  // false for kNone, or when there were too few usable correspondences
  int correspondences = 0;
  double rms = 0.0;  // RMS distance of the correspondences after alignment (reference units)
  Eigen::Matrix4d reference_from_estimate = Eigen::Matrix4d::Identity();
  // Why a similarity was asked for and not applied ("" otherwise), e.g. "only 2 images are in both
  // models (by NAME); 3 are needed".
  std::string not_applied;
};

Alignment AlignEstimate(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                        AlignmentMethod method);

// The estimate's 3D structure (points and lines; not poses, which the comparison does not use) under
// X ↦ T·X for a similarity T. Lines keep unit Plücker coordinates.
colmap::Reconstruction TransformedStructure(const colmap::Reconstruction& estimate, const Eigen::Matrix4d& T);

}  // namespace evaluation
}  // namespace plucker
