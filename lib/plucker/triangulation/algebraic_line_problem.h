#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "plucker/geometry/plucker_line.h"
#include "plucker/triangulation/line_triangulation_result.h"
#include "plucker/types.h"

namespace plucker {

// One view of a line track: the camera, its image size (for the normalisation), and measured points on
// the image line. A segment observation contributes its two endpoints; a point-set observation all its
// points. Pixel coordinates are those of P.
struct LineObservation {
  Matrix34d P = Matrix34d::Zero();
  double width = 0.0;
  double height = 0.0;
  std::vector<Eigen::Vector2d> points;
};

// The algebraic cost a(L) = LᵀAL of Wu et al. (2015, Eq. 6), defined so that it is reproducible: the
// paper leaves the scaling open and neither the unit-norm constraint nor the algebraic error is
// invariant to the world frame. plucker fixes it as follows.
//  1. Per track, the world similarity T (X_world = T·X_norm = scale·X_norm + center) that moves the
//     centroid of the track's camera centres to the origin and their mean distance from it to 1.
//  2. Per view of width w and height h, s = max(w, h)/2 and N = [1/s 0 −w/(2s); 0 1/s −h/(2s); 0 0 1].
//  3. Each view's line projection matrix is computed from N·P·T and scaled to unit Frobenius norm; the
//     measurements are the normalised homogeneous points N·x.
//  A = Σᵢ 𝒫ᵢᵀ (Σⱼ xᵢⱼ xᵢⱼᵀ) 𝒫ᵢ. LIN, LINa and OPTa solve min LᵀAL s.t. LᵀKL = 0, |L| = 1 in that
//  frame; ToWorld() maps the solution back.
// Options shared by every line method (lin, lina, opta, opta-enum, ml).
struct LineTriangulationOptions {
  // Degenerate tracks. Each view's back-projected plane holds the line and the view's camera centre;
  // where those planes are (nearly) one plane for all views, the line lies in that plane with the camera
  // centres (it is parallel to, or meets, a straight camera path) and the data do not fix its position
  // in the plane. A track is kDegenerate unless two of its views' back-projected planes are at least
  // this many degrees apart — the line counterpart of COLMAP's triangulation angle (1.5° for points);
  // 1° is LIMAP's line_tri_angle_threshold. With 1 px noise on a 100 px segment a plane is uncertain by
  // ~0.5°: below 1° the line's depth is mostly noise.
  double min_plane_angle_deg = 1.0;
};

struct AlgebraicLineProblem {
  Matrix6d A = Matrix6d::Zero();
  int num_views = 0;
  // Back-projection planes (normalised frame) of the least-squares image lines of the first two views.
  // With two views the algebraic problem is degenerate — every line through either camera centre that
  // lies in the other view's plane has zero cost, and the noise cannot break the tie — so all algebraic
  // methods return the intersection of these planes instead: the unique line whose images are the two
  // fitted lines, which is what the algebraic minimiser tends to as the views become three or more.
  Eigen::Vector4d first_planes[2];
  double scale = 1.0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();

  // Per view, the camera centre (world frame).
  const Eigen::Vector3d& camera_center(int view) const {
    return num_views <= kStackViews ? stack_centers_[view] : heap_centers_[view];
  }
  // The camera path: the line through the centres' centroid (`center`, the origin of the normalised
  // frame) along `path_direction` (unit, towards the centre farthest from the centroid).
  Eigen::Vector3d path_direction = Eigen::Vector3d::UnitX();
  // The largest distance of a centre from the path (normalised units: the centres' mean distance from
  // their centroid is 1), or the first one found ≥ `enough`. Zero when the centres are collinear: then
  // the path passes through every centre, every view projects it to nothing, and it has zero algebraic
  // cost (see line_centre_guard.h).
  double PathDeviation(double enough = std::numeric_limits<double>::infinity()) const;

  PluckerLine ToWorld(const PluckerLine& line_in_norm) const { return TransformLine(line_in_norm, scale, center); }
  // The inverse of ToWorld: a world line expressed in the normalised frame, unit norm.
  PluckerLine ToNormalized(const PluckerLine& line_in_world) const;

  // Storage for the centres without a heap allocation for typical tracks.
  static constexpr int kStackViews = 32;
  Eigen::Vector3d* MutableCenters(int num);

 private:
  Eigen::Vector3d stack_centers_[kStackViews];
  std::vector<Eigen::Vector3d> heap_centers_;
};

// Builds the problem. Returns kOk, or a status whose message names the view at fault: fewer than two
// views, non-finite input, a view with fewer than two distinct points (it saw the line as a point, as
// when the line passes through its centre), coincident camera centres, a camera at infinity, or — as
// kDegenerate — back-projected planes all within options.min_plane_angle_deg of each other.
TriangulationStatus BuildAlgebraicLineProblem(const std::vector<LineObservation>& views,
                                              const LineTriangulationOptions& options, AlgebraicLineProblem* problem,
                                              std::string* message);
// With the default options.
TriangulationStatus BuildAlgebraicLineProblem(const std::vector<LineObservation>& views, AlgebraicLineProblem* problem,
                                              std::string* message);

// The largest angle (radians) between two views' back-projected planes — of each view's total-least-
// squares image line — as the degeneracy test measures it: the angle the camera centres subtend around
// the line (exactly, on noise-free data). O(n²).
double BackProjectedPlaneSpread(const std::vector<LineObservation>& views);

}  // namespace plucker

namespace plucker {

// Packs a normalised-frame solution into a result: cost LᵀAL and Klein residual in the normalised frame,
// the line mapped to the world frame. Reports kFailed rather than returning a non-finite line.
LineTriangulation MakeLineTriangulation(const AlgebraicLineProblem& problem, const Vector6d& line_in_norm);

// Two views: the intersection of the back-projected least-squares planes (see first_planes).
LineTriangulation TriangulateTwoViews(const AlgebraicLineProblem& problem);

// Checks a method's solution against the camera centres and replaces or refuses it (line_centre_guard.h):
// not through a centre, and not the path of collinear centres.
LineTriangulation CheckAgainstCameraCenters(const std::vector<LineObservation>& views,
                                            const AlgebraicLineProblem& problem, LineTriangulation solution);

// Runs `solve` (problem → a LineTriangulation from MakeLineTriangulation) on the problem built from
// `views` (the two-view intersection with two views), then CheckAgainstCameraCenters on its solution.
template <typename Solver>
LineTriangulation TriangulateWith(const std::vector<LineObservation>& views, const LineTriangulationOptions& options,
                                  Solver&& solve) {
  AlgebraicLineProblem problem;
  LineTriangulation result;
  result.status = BuildAlgebraicLineProblem(views, options, &problem, &result.message);
  if (result.status != TriangulationStatus::kOk) return result;
  return CheckAgainstCameraCenters(views, problem,
                                   problem.num_views == 2 ? TriangulateTwoViews(problem) : solve(problem));
}

}  // namespace plucker
