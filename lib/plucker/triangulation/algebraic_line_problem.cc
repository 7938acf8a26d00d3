#include "plucker/triangulation/algebraic_line_problem.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plucker/base/math_constants.h"
#include "plucker/geometry/projective_camera.h"

namespace plucker {

namespace {

// Points closer than this (in units of the half image size) count as one point.
constexpr double kMinPointSpread = 1e-9;

std::string ViewMessage(size_t view, const char* what) { return "view " + std::to_string(view) + ": " + what; }

// sin² of the threshold; the default's is a constant (sin 1° = 0.017452406437283512), which keeps the
// trigonometry off the hot path.
double ThresholdSin2(double degrees) {
  if (degrees == 1.0) return 0.017452406437283512 * 0.017452406437283512;
  const double s = std::sin(std::clamp(degrees, 0.0, 90.0) * kPi / 180.0);
  return s * s;
}

// Raw moments of a view's measured points in the normalised image coordinates u = (x − w/2)/s,
// v = (y − h/2)/s, s = max(w, h)/2.
struct PointMoments {
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
};

// The normal Mᵀl of the view's back-projected plane (any scale), l the total-least-squares image line of
// the points (through their centroid along their principal axis), from their moments: no pass over
// the points, one square root. Requires points that span a line.
Eigen::Vector3d PlaneNormal(const LineObservation& view, const PointMoments& moments) {
  const double mx = moments.sx / moments.n;
  const double my = moments.sy / moments.n;
  const double a = moments.sxx / moments.n - mx * mx - (moments.syy / moments.n - my * my);  // cxx − cyy
  const double b = 2.0 * (moments.sxy / moments.n - mx * my);                                // 2·cxy
  const double r = std::sqrt(a * a + b * b);
  // The principal direction, by whichever of two equivalent formulas does not cancel.
  const double dx = a >= 0.0 ? a + r : b;
  const double dy = a >= 0.0 ? b : r - a;
  // The line through (mx, my) along (dx, dy) in normalised coordinates, then in pixels (lᵀN), up to scale.
  const double s = 0.5 * std::max(view.width, view.height);
  const Eigen::Vector3d line(-dy, dx, s * (dy * mx - dx * my) + dy * 0.5 * view.width - dx * 0.5 * view.height);
  return view.P.leftCols<3>().transpose() * line;
}

// True if sin²(angle between the planes with normals a and b) ≥ threshold_sin2; no division.
bool PlanesApart(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double threshold_sin2) {
  return a.cross(b).squaredNorm() >= threshold_sin2 * a.squaredNorm() * b.squaredNorm();
}

}  // namespace

double BackProjectedPlaneSpread(const std::vector<LineObservation>& views) {
  std::vector<Eigen::Vector3d> normals;
  for (const LineObservation& view : views) {
    const double s = 0.5 * std::max(view.width, view.height);
    PointMoments m;
    for (const Eigen::Vector2d& x : view.points) {
      const double u = (x.x() - 0.5 * view.width) / s;
      const double v = (x.y() - 0.5 * view.height) / s;
      m.n += 1.0, m.sx += u, m.sy += v, m.sxx += u * u, m.sxy += u * v, m.syy += v * v;
    }
    if (m.n > 0.0) normals.push_back(PlaneNormal(view, m).normalized());
  }
  double best = 0.0;
  for (size_t i = 0; i < normals.size(); ++i) {
    for (size_t j = i + 1; j < normals.size(); ++j) best = std::max(best, normals[i].cross(normals[j]).squaredNorm());
  }
  return std::asin(std::min(1.0, std::sqrt(best)));
}

double AlgebraicLineProblem::PathDeviation(double enough) const {
  const double limit_squared = enough * enough * scale * scale;
  double deviation_squared = 0.0;
  for (int i = 0; i < num_views && deviation_squared < limit_squared; ++i) {
    deviation_squared = std::max(deviation_squared, (camera_center(i) - center).cross(path_direction).squaredNorm());
  }
  return std::sqrt(deviation_squared) / scale;
}

PluckerLine AlgebraicLineProblem::ToNormalized(const PluckerLine& line_in_world) const {
  // Inverse similarity: X_norm = (1/scale)·X_world − center/scale.
  return TransformLine(line_in_world, 1.0 / scale, -center / scale);
}

Eigen::Vector3d* AlgebraicLineProblem::MutableCenters(int num) {
  if (num <= kStackViews) return stack_centers_;
  heap_centers_.resize(static_cast<size_t>(num));
  return heap_centers_.data();
}

TriangulationStatus BuildAlgebraicLineProblem(const std::vector<LineObservation>& views, AlgebraicLineProblem* problem,
                                              std::string* message) {
  return BuildAlgebraicLineProblem(views, LineTriangulationOptions(), problem, message);
}

TriangulationStatus BuildAlgebraicLineProblem(const std::vector<LineObservation>& views,
                                              const LineTriangulationOptions& options, AlgebraicLineProblem* problem,
                                              std::string* message) {
  if (views.size() < 2) {
    *message = "a line track needs at least 2 views, got " + std::to_string(views.size());
    return TriangulationStatus::kFailed;
  }
  const int num_views = static_cast<int>(views.size());
  // Camera centres, computed once, kept in the problem (stack storage for typical tracks).
  Eigen::Vector3d* centers = problem->MutableCenters(num_views);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < views.size(); ++i) {
    const LineObservation& view = views[i];
    if (!view.P.allFinite()) {
      *message = ViewMessage(i, "camera matrix is not finite");
      return TriangulationStatus::kFailed;
    }
    if (!(view.width > 0.0 && view.height > 0.0 && std::isfinite(view.width) && std::isfinite(view.height))) {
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
  int farthest_center = 0;
  double farthest_distance = 0.0;
  for (int i = 0; i < num_views; ++i) {
    const double distance = (centers[i] - centroid).norm();
    mean_distance += distance;
    if (distance > farthest_distance) farthest_distance = distance, farthest_center = i;
  }
  mean_distance /= static_cast<double>(views.size());
  if (!(mean_distance > 1e-12 * (1.0 + centroid.norm()))) {
    *message = "camera centres coincide: the track has no baseline";
    return TriangulationStatus::kDegenerate;
  }
  // The camera path: the line through the centres' centroid towards the farthest one (exactly the line
  // through all of them when they are collinear).
  problem->path_direction = (centers[farthest_center] - centroid) / farthest_distance;

  // The degeneracy test, on the fly: the first view's plane, and whether a later one is far enough
  // from it (then the largest angle between two planes is, too).
  const double threshold_sin2 = ThresholdSin2(options.min_plane_angle_deg);
  Eigen::Vector3d first_normal = Eigen::Vector3d::Zero();
  bool planes_apart = false;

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
    if (!planes_apart) {
      const Eigen::Vector3d normal =
          PlaneNormal(view, PointMoments{static_cast<double>(view.points.size()), sx, sy, sxx, sxy, syy});
      if (i == 0) first_normal = normal;
      planes_apart = i > 0 && PlanesApart(first_normal, normal, threshold_sin2);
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
  if (!planes_apart) {
    // Rare: the exact largest angle between two planes decides, and goes in the message.
    const double spread = BackProjectedPlaneSpread(views);
    if (!(std::sin(spread) * std::sin(spread) >= threshold_sin2)) {
      char angles[96];
      std::snprintf(angles, sizeof(angles), "within %.3g deg of each other (minimum %g deg)", spread * 180.0 / kPi,
                    options.min_plane_angle_deg);
      *message = "the back-projected planes of all " + std::to_string(num_views) + " views are " + angles +
                 ": the line lies in one plane with the camera centres (parallel to or meeting their path), so "
                 "its position in that plane is undetermined";
      return TriangulationStatus::kDegenerate;
    }
  }
  problem->A = A.selfadjointView<Eigen::Upper>();
  problem->num_views = num_views;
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
