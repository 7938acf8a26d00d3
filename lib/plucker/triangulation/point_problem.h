#pragma once

#include <cmath>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "plucker/triangulation/point_triangulation_result.h"
#include "plucker/types.h"

namespace plucker {

// The normalised form of one point track shared by all point methods.
//  - World: X_world = scale·X_norm + center, with the centroid of the camera centres at the origin and
//    their mean distance from it equal to 1 (the linear solve is not invariant to the world frame).
//  - Image: Kanatani's scaled coordinates x = ((u − c_u)/f0, (v − c_v)/f0, 1), with one f0 per track
//    (the largest image side) so that Σ|x̃|² is the pixel reprojection error divided by f0², the same
//    objective for every method. Shifting by the image centre (c_u, c_v) is an isometry per view, so
//    it does not move the optimum; it only conditions the tensors.
//  - Cameras: N_k·P_k·T scaled to unit Frobenius norm, N_k the map from pixels to scaled coordinates,
//    T the world similarity above, so that x_k ∝ cameras[k]·X_norm.
// Kept in a reusable object so that the hot path allocates only when a longer track comes along.
struct PointProblem {
  int num_views = 0;
  double f0 = 1.0;
  double scale = 1.0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  std::vector<Matrix34d> cameras;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> image_centers;
  std::vector<Eigen::Vector3d> camera_centers;  // world frame
  std::vector<double> det_sign;                 // sign of det(M_k) of the input P_k times depth_sign
};

// The stopping rule shared by the optimal corrections (trifocal, trifocal-dense, two-view): Kanatani's
// E = Σ|x̃|² changed by less than 1e-12 relative, or by less than `floor` (scaled units, 1 ≈ the image
// size) where E itself sits at rounding level. Each correction caps its iterations at
// kCorrectionMaxIterations.
constexpr int kCorrectionMaxIterations = 100;
inline bool CorrectionConverged(double e, double e_prev, double floor) {
  return std::abs(e - e_prev) <= 1e-12 * e + floor;
}

// Validates the track and builds its normalised form. Returns kOk, or a status whose message names the
// view(s) at fault: fewer than two views, non-finite input, a repeated image id, a camera whose centre
// is at infinity (or a rank-deficient P), or two cameras with coincident centres among views at most
// two apart (those share a trifocal tensor; elsewhere a repeated centre does not harm any method).
PointTriangulationStatus BuildPointProblem(const std::vector<PointObservation>& views, PointProblem* problem,
                                           std::string* message);

// Fills `result` from a homogeneous solution in the normalised frame: the world point, per-view pixel
// errors, the triangulation angle and cheirality. Sets status kOk, kBehindCamera, kAtInfinity or
// kFailed (non-finite solution); iterations/scaled_error are left to the caller.
void FinishPointTriangulation(const std::vector<PointObservation>& views, const PointProblem& problem,
                              const Eigen::Vector4d& point_in_norm, PointTriangulation* result);

// The homogeneous linear (DLT) solution in the normalised frame from the given scaled image points
// (problem.points, or corrected points): the eigenvector of the smallest eigenvalue of AᵀA, where
// A stacks u·p3ᵀ − p1ᵀ and v·p3ᵀ − p2ᵀ of every view. O(M): only the 4×4 AᵀA is formed.
Eigen::Vector4d LinearPointInNorm(const PointProblem& problem, const std::vector<Eigen::Vector3d>& points);

// The same for image points that are consistent (the output of an optimal correction): AᵀA then has
// rank 3, and its adjugate is λ₁λ₂λ₃·v₀v₀ᵀ, so its largest column is the null vector v₀ up to rounding —
// about a tenth of the cost of the eigensolver. Not for noisy points (it would not be the DLT).
Eigen::Vector4d ConsistentPointInNorm(const PointProblem& problem, const std::vector<Eigen::Vector3d>& points);

}  // namespace plucker
