#include "plucker/triangulation/line_conditioning.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plucker/base/upper_median.h"
#include "plucker/geometry/projective_camera.h"

namespace plucker {
namespace {

// A unit vector perpendicular to the unit `u`, from the world axis least aligned with it.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& u) {
  Eigen::Index axis = 0;
  u.cwiseAbs().minCoeff(&axis);
  return u.cross(Eigen::Vector3d::Unit(axis)).normalized();
}

// Adds one view's rows JᵀJ to `information`; false when the view sees the line as a point.
bool AddView(const LineObservation& view, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
             const Eigen::Matrix<double, 3, 4>& p1_from_delta, const Eigen::Matrix<double, 3, 4>& p2_from_delta,
             Eigen::Matrix4d* information) {
  const Eigen::Matrix3d M = view.P.leftCols<3>();
  const Eigen::Vector3d u = M * p1 + view.P.col(3);
  const Eigen::Vector3d v = M * p2 + view.P.col(3);
  const Eigen::Vector3d l = u.cross(v);
  const double n = std::hypot(l.x(), l.y());
  // Relative to |u||v|: the image line's direction vanishes when the centre is on the line (u ∥ v).
  if (!(n > 1e-12 * u.norm() * v.norm())) return false;
  // l = u × v: ∂l/∂u = −[v]×, ∂l/∂v = [u]×.
  const Eigen::Matrix<double, 3, 4> l_from_delta = -Skew(v) * M * p1_from_delta + Skew(u) * M * p2_from_delta;
  for (const Eigen::Vector2d& point : view.points) {
    const Eigen::Vector3d x(point.x(), point.y(), 1.0);
    // r = lᵀx / n(l), n = √(l₁² + l₂²).
    const double r = l.dot(x) / n;
    const Eigen::Vector3d r_from_l = x / n - (r / (n * n)) * Eigen::Vector3d(l.x(), l.y(), 0.0);
    const Eigen::Matrix<double, 1, 4> row = r_from_l.transpose() * l_from_delta;
    *information += row.transpose() * row;
  }
  return true;
}

}  // namespace

LineConditioning MeasureLineConditioning(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                         const std::vector<LineObservation>& views) {
  LineConditioning result;
  result.sigma = result.relative_sigma = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d axis = p2 - p1;
  if (!axis.allFinite() || !(axis.norm() > 0.0)) return result;
  const Eigen::Vector3d u = axis.normalized();
  const Eigen::Vector3d e1 = Perpendicular(u);
  const Eigen::Vector3d e2 = u.cross(e1);
  Eigen::Matrix<double, 3, 4> p1_from_delta, p2_from_delta;
  p1_from_delta << e1, e2, -e1, -e2;
  p2_from_delta << e1, e2, e1, e2;
  const Eigen::Vector3d midpoint = 0.5 * (p1 + p2);
  std::vector<double> distances;
  for (const LineObservation& view : views) {
    if (!AddView(view, p1, p2, p1_from_delta, p2_from_delta, &result.information)) continue;
    ++result.views_used;
    const Eigen::Vector3d centre = CameraCenter(view.P);  // not finite for a camera at infinity
    if (centre.allFinite()) distances.push_back((centre - midpoint).norm());
  }
  if (!distances.empty()) result.depth = UpperMedian(std::move(distances));
  if (result.views_used < 2 || !result.information.allFinite()) return result;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(result.information, Eigen::EigenvaluesOnly);
  const double smallest = eigen.eigenvalues()(0);
  const double largest = eigen.eigenvalues()(3);
  // Below this ratio the smallest eigenvalue is rounding, not information.
  if (!(smallest > 1e-14 * largest)) return result;
  result.sigma = 1.0 / std::sqrt(smallest);
  if (result.depth > 0.0) result.relative_sigma = result.sigma / result.depth;
  return result;
}

}  // namespace plucker
