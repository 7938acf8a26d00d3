#include "plucker/triangulation/line_centre_guard.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "plucker/base/math_constants.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/klein.h"

namespace plucker {

namespace {

// The plane through the line (m; d) and the centre c has normal c × d − m (the negated moment of the
// line about c), of norm distance(c, line)·|d|.
Eigen::Vector3d PlaneNormal(const Vector6d& line, const Eigen::Vector3d& center) {
  return center.cross(line.tail<3>()) - line.head<3>();
}

// The nearest centre to a world line (any scale), in normalised units, in one pass over the views.
struct CenterMeasure {
  double clearance = kInfinity;
  int nearest_view = 0;
};

CenterMeasure MeasureAgainstCenters(const AlgebraicLineProblem& problem, const Vector6d& line_in_world) {
  CenterMeasure measure;
  const double d_squared = line_in_world.tail<3>().squaredNorm();
  if (!(d_squared > 0.0)) return measure;  // a line at infinity: far from every centre
  // |normal| = distance · |d|: compare squares, one root at the end.
  double nearest = kInfinity;
  for (int i = 0; i < problem.num_views; ++i) {
    const double normal_squared = PlaneNormal(line_in_world, problem.camera_center(i)).squaredNorm();
    if (normal_squared < nearest) nearest = normal_squared, measure.nearest_view = i;
  }
  measure.clearance = std::sqrt(nearest / d_squared) / problem.scale;
  return measure;
}

// The back-projected plane (normalised frame) of view i's least-squares image line.
Eigen::Vector4d ViewPlane(const LineObservation& view, const AlgebraicLineProblem& problem) {
  const double s = 0.5 * std::max(view.width, view.height);
  Eigen::Matrix3d N;
  N << 1.0 / s, 0.0, -view.width / (2.0 * s), 0.0, 1.0 / s, -view.height / (2.0 * s), 0.0, 0.0, 1.0;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector2d& x : view.points) {
    const Eigen::Vector3d xn = N * x.homogeneous();
    scatter += xn * xn.transpose();
  }
  Matrix34d P_world_norm;
  P_world_norm << problem.scale * view.P.leftCols<3>(), view.P.leftCols<3>() * problem.center + view.P.col(3);
  const Eigen::Vector3d line = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
  return (N * P_world_norm).transpose() * line;
}

}  // namespace

double NearestCenterDistance(const AlgebraicLineProblem& problem, const Vector6d& line_in_norm, int* view) {
  const CenterMeasure measure = MeasureAgainstCenters(problem, problem.ToWorld(PluckerLine(line_in_norm)).coords());
  *view = measure.nearest_view;
  return measure.clearance;
}

bool PathExcludedLine(const AlgebraicLineProblem& problem, Vector6d* line_in_norm) {
  Vector6d path;
  path << Eigen::Vector3d::Zero(), problem.path_direction;
  // An orthonormal basis of path⊥: the last five columns of the Householder Q of `path`.
  const Eigen::HouseholderQR<Vector6d> qr(path);
  const Matrix6d Q = qr.householderQ();
  const Eigen::Matrix<double, 6, 5> basis = Q.rightCols<5>();
  const Eigen::Matrix<double, 5, 5> restricted = basis.transpose() * problem.A * basis;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 5, 5>> eigen(restricted);
  const Vector6d x = basis * eigen.eigenvectors().col(0);
  const double coupling = KleinProduct(x, path);  // xᵀKT: zero when the line is coplanar with the path
  if (!(std::abs(coupling) > 1e-9)) return false;
  const Vector6d line = x - (0.5 * KleinProduct(x, x) / coupling) * path;
  *line_in_norm = line.normalized();
  return line_in_norm->allFinite();
}

Vector6d BestPlanePairLine(const std::vector<LineObservation>& views, const AlgebraicLineProblem& problem) {
  std::vector<Eigen::Vector3d> normals;
  std::vector<Eigen::Vector4d> planes;
  for (const LineObservation& view : views) {
    planes.push_back(ViewPlane(view, problem));
    normals.push_back(planes.back().head<3>().normalized());
  }
  size_t best_i = 0;
  size_t best_j = 1;
  double best = -1.0;
  for (size_t i = 0; i < planes.size(); ++i) {
    for (size_t j = i + 1; j < planes.size(); ++j) {
      const double sin_angle = normals[i].cross(normals[j]).norm();
      if (sin_angle > best) best = sin_angle, best_i = i, best_j = j;
    }
  }
  return PluckerLine::FromPlanes(planes[best_i], planes[best_j]).coords().normalized();
}

double LineReprojectionCost(const std::vector<LineObservation>& views, const PluckerLine& line_in_world) {
  double cost = 0.0;
  for (const LineObservation& view : views) {
    const Eigen::Vector3d l = LineProjectionMatrix(view.P) * line_in_world.coords();
    const double normal = l.head<2>().norm();
    if (!(normal > 1e-300)) return kInfinity;
    for (const Eigen::Vector2d& x : view.points) {
      const double distance = l.dot(x.homogeneous()) / normal;
      cost += distance * distance;
    }
  }
  return std::isfinite(cost) ? cost : kInfinity;
}

LineTriangulation CheckAgainstCameraCenters(const std::vector<LineObservation>& views,
                                            const AlgebraicLineProblem& problem, LineTriangulation solution) {
  if (!solution.ok()) return solution;
  const CenterMeasure own_measure = MeasureAgainstCenters(problem, solution.line.coords());
  const bool own_clear = own_measure.clearance >= kCenterClearance;
  const bool collinear = problem.num_views >= 3 && problem.PathDeviation(kNearlyCollinear) < kNearlyCollinear;
  if (own_clear && !collinear) return solution;

  // The candidates clear of every centre; the least reprojection error wins.
  double best_cost = kInfinity;
  Vector6d best = Vector6d::Zero();
  bool best_is_own = false;
  auto consider = [&](const Vector6d& line_in_norm, bool is_own) {
    const PluckerLine world = problem.ToWorld(PluckerLine(line_in_norm));
    if (MeasureAgainstCenters(problem, world.coords()).clearance < kCenterClearance) return;
    const double cost = LineReprojectionCost(views, world);
    if (cost < best_cost) best_cost = cost, best = line_in_norm, best_is_own = is_own;
  };
  if (own_clear) consider(problem.ToNormalized(solution.line).coords(), true);
  Vector6d path_excluded;
  if (collinear && PathExcludedLine(problem, &path_excluded)) consider(path_excluded, false);
  if (!(best_cost < kInfinity)) consider(BestPlanePairLine(views, problem), false);

  if (!(best_cost < kInfinity)) {
    LineTriangulation degenerate;
    degenerate.status = TriangulationStatus::kDegenerate;
    degenerate.message =
        "every solution passes through a camera centre (view " + std::to_string(own_measure.nearest_view) + ")";
    return degenerate;
  }
  if (best_is_own) return solution;
  LineTriangulation replaced = MakeLineTriangulation(problem, best);
  replaced.iterations = solution.iterations;
  replaced.note = own_clear ? "the camera centres are (nearly) collinear: the line clear of their path fits the "
                              "observations better than the algebraic optimum"
                            : "the algebraic optimum passes through the centre of view " +
                                  std::to_string(own_measure.nearest_view) +
                                  (collinear ? " (the centres are collinear: it is their path)" : "") +
                                  "; used the best line clear of the centres";
  return replaced;
}

}  // namespace plucker
