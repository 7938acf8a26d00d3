#include "plucker/triangulation/algebraic_line_problem.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "plucker/geometry/projective_camera.h"

namespace plucker {

namespace {

// Points closer than this (in units of the half image size) count as one point.
constexpr double kMinPointSpread = 1e-9;

std::string ViewMessage(size_t view, const char* what) {
  return "view " + std::to_string(view) + ": " + what;
}

}  // namespace

PluckerLine AlgebraicLineProblem::ToNormalized(const PluckerLine& line_in_world) const {
  // Inverse similarity: X_norm = (1/scale)·X_world − center/scale.
  return TransformLine(line_in_world, 1.0 / scale, -center / scale);
}

TriangulationStatus BuildAlgebraicLineProblem(const std::vector<LineObservation>& views,
                                              AlgebraicLineProblem* problem, std::string* message) {
  if (views.size() < 2) {
    *message = "a line track needs at least 2 views, got " + std::to_string(views.size());
    return TriangulationStatus::kFailed;
  }
  // Camera centres, computed once: a stack buffer keeps typical tracks allocation-free.
  constexpr size_t kStackViews = 32;
  Eigen::Vector3d stack_centers[kStackViews];
  std::vector<Eigen::Vector3d> heap_centers(views.size() > kStackViews ? views.size() : 0);
  Eigen::Vector3d* centers = views.size() > kStackViews ? heap_centers.data() : stack_centers;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < views.size(); ++i) {
    const LineObservation& view = views[i];
    if (!view.P.allFinite()) {
      *message = ViewMessage(i, "camera matrix is not finite");
      return TriangulationStatus::kFailed;
    }
    if (!(view.width > 0.0 && view.height > 0.0 && std::isfinite(view.width) &&
          std::isfinite(view.height))) {
      *message = ViewMessage(i, "image size must be positive and finite");
      return TriangulationStatus::kFailed;
    }
    const double m_norm = view.P.leftCols<3>().norm();
    if (!(std::abs(view.P.leftCols<3>().determinant()) > 1e-14 * m_norm * m_norm * m_norm)) {
      *message = ViewMessage(i, "camera is at infinity (singular left 3x3 block)");
      return TriangulationStatus::kFailed;
    }
    centers[i] = CameraCenter(view.P);
    centroid += centers[i];
  }
  centroid /= static_cast<double>(views.size());
  double mean_distance = 0.0;
  for (size_t i = 0; i < views.size(); ++i) mean_distance += (centers[i] - centroid).norm();
  mean_distance /= static_cast<double>(views.size());
  if (!(mean_distance > 1e-12 * (1.0 + centroid.norm()))) {
    *message = "camera centres coincide: the track has no baseline";
    return TriangulationStatus::kDegenerate;
  }


  Matrix6d A = Matrix6d::Zero();
  for (size_t i = 0; i < views.size(); ++i) {
    const LineObservation& view = views[i];
    const double s = 0.5 * std::max(view.width, view.height);
    Eigen::Matrix3d N;
    N << 1.0 / s, 0.0, -view.width / (2.0 * s), 0.0, 1.0 / s, -view.height / (2.0 * s), 0.0, 0.0, 1.0;

    // Σ xₙxₙᵀ from the raw moments of the centred, scaled points (xₙ = N·x): no 3×3 work per point.
    const double cx = 0.5 * view.width;
    const double cy = 0.5 * view.height;
    const double inv_s = 1.0 / s;  // multiplications, not ~3 divisions per point
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
    double farthest = 0.0;  // squared distance from the first point, for the one-point test
    for (const Eigen::Vector2d& x : view.points) {
      if (!x.allFinite()) {
        *message = ViewMessage(i, "measurement is not finite");
        return TriangulationStatus::kFailed;
      }
      const double u = (x.x() - cx) * inv_s;
      const double v = (x.y() - cy) * inv_s;
      sx += u, sy += v, sxx += u * u, sxy += u * v, syy += v * v;
      farthest = std::max(farthest, (x - view.points.front()).squaredNorm() * (inv_s * inv_s));
    }
    if (!(farthest > kMinPointSpread * kMinPointSpread)) {
      *message = ViewMessage(i, "measurements do not span a line (fewer than two distinct points)");
      return TriangulationStatus::kDegenerate;
    }
    Eigen::Matrix3d scatter;
    scatter << sxx, sxy, sx, sxy, syy, sy, sx, sy, static_cast<double>(view.points.size());
    Matrix34d P_world_norm;  // P·T = [scale·M | M·center + p₄]
    P_world_norm << mean_distance * view.P.leftCols<3>(), view.P.leftCols<3>() * centroid + view.P.col(3);
    const Matrix34d P_norm = N * P_world_norm;
    if (views.size() == 2) {
      // The algebraic line fit of Eq. (4): the scatter's eigenvector of least eigenvalue.
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> fit(scatter);
      problem->first_planes[i] = P_norm.transpose() * fit.eigenvectors().col(0);
    }
    Matrix36d projection = LineProjectionMatrix(P_norm);
    projection *= 1.0 / projection.norm();
    // A += 𝒫ᵀS𝒫, upper triangle only (A is symmetric): half the multiply-adds of the full product.
    const Matrix36d weighted = scatter * projection;
    for (int c = 0; c < 6; ++c) {
      for (int r = 0; r <= c; ++r) A(r, c) += projection.col(r).dot(weighted.col(c));
    }
  }
  problem->A = A.selfadjointView<Eigen::Upper>();
  problem->num_views = static_cast<int>(views.size());
  problem->scale = mean_distance;
  problem->center = centroid;
  return TriangulationStatus::kOk;
}

}  // namespace plucker

namespace plucker {

LineTriangulation TriangulateTwoViews(const AlgebraicLineProblem& problem) {
  const PluckerLine line = PluckerLine::FromPlanes(problem.first_planes[0], problem.first_planes[1]);
  if (!(line.coords().norm() > 1e-12 * problem.first_planes[0].norm() * problem.first_planes[1].norm())) {
    LineTriangulation result;
    result.status = TriangulationStatus::kDegenerate;
    result.message = "the two back-projected planes coincide (the line lies in the epipolar plane)";
    return result;
  }
  return MakeLineTriangulation(problem, line.coords());
}

LineTriangulation MakeLineTriangulation(const AlgebraicLineProblem& problem, const Vector6d& line_in_norm) {
  LineTriangulation result;
  const Vector6d l = line_in_norm.normalized();
  if (!l.allFinite()) {
    result.status = TriangulationStatus::kFailed;
    result.message = "solver produced a non-finite line";
    return result;
  }
  result.algebraic_cost = l.dot(problem.A * l);
  result.klein_residual = l.head<3>().dot(l.tail<3>());
  result.line = problem.ToWorld(PluckerLine(l));
  result.status = TriangulationStatus::kOk;
  return result;
}

}  // namespace plucker
