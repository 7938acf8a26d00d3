#include "plucker/triangulation/point_two_view.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "plucker/triangulation/point_problem.h"
#include "plucker/triangulation/trifocal_tensor.h"

namespace plucker {

namespace {

// Floor for E at rounding level (scaled units, 1 ≈ the image size: 1e-20 ≈ 1e-14 px²): noise-free input,
// and points next to the baseline, where the epipolar gradient is small and rounding in x̂₁ᵀF x̂₀ is
// amplified.
constexpr double kTwoViewAbsoluteTolerance = 1e-20;

}  // namespace

PointTriangulation TriangulatePointTwoView(const std::vector<PointObservation>& views, const PointProblem& problem,
                                           std::vector<Eigen::Vector2d>* corrected) {
  PointTriangulation result;
  const Eigen::Matrix3d f = FundamentalFromCameras(problem.cameras[0], problem.cameras[1]);
  const Eigen::Vector3d& x0 = problem.points[0];
  const Eigen::Vector3d& x1 = problem.points[1];
  Eigen::Vector3d xh0 = x0, xh1 = x1;
  Eigen::Vector2d xt0 = Eigen::Vector2d::Zero(), xt1 = Eigen::Vector2d::Zero();
  double e_prev = std::numeric_limits<double>::infinity();
  double e = 0.0;
  int iteration = 0;
  bool converged = false;
  while (iteration < kCorrectionMaxIterations) {
    ++iteration;
    const Eigen::Vector2d g0 = (f.transpose() * xh1).head<2>();  // ∂/∂x̂₀ of x̂₁ᵀF x̂₀
    const Eigen::Vector2d g1 = (f * xh0).head<2>();              // ∂/∂x̂₁
    const double den = g0.squaredNorm() + g1.squaredNorm();
    if (!(den > 0.0)) {
      result.status = PointTriangulationStatus::kDegenerate;
      result.message = "views 0 and 1: the epipolar constraint has a zero gradient (observation at an epipole)";
      return result;
    }
    const double num = xh1.dot(f * xh0) + g0.dot(xt0) + g1.dot(xt1);
    xt0 = (num / den) * g0;
    xt1 = (num / den) * g1;
    xh0.head<2>() = x0.head<2>() - xt0;
    xh1.head<2>() = x1.head<2>() - xt1;
    e = xt0.squaredNorm() + xt1.squaredNorm();
    if (CorrectionConverged(e, e_prev, kTwoViewAbsoluteTolerance)) {
      converged = true;
      break;
    }
    e_prev = e;
  }
  if (!converged) {
    result.status = PointTriangulationStatus::kFailed;
    result.message = "two-view correction did not converge in " + std::to_string(kCorrectionMaxIterations) +
                     " iterations (observations near the epipoles: the point is close to the baseline?)";
    return result;
  }
  thread_local std::vector<Eigen::Vector3d> hat;
  hat.assign({xh0, xh1});
  FinishPointTriangulation(views, problem, ConsistentPointInNorm(problem, hat), &result);
  result.iterations = iteration;
  result.scaled_error = e;
  if (corrected != nullptr) {
    corrected->resize(2);
    for (int k = 0; k < 2; ++k) (*corrected)[k] = hat[k].head<2>() * problem.f0 + problem.image_centers[k];
  }
  return result;
}

std::pair<int, int> BestConditionedViewPair(const std::vector<PointObservation>& views) {
  std::vector<Eigen::Vector3d> rays;
  for (const PointObservation& view : views) {
    // The ray direction M⁻¹·x̃ (any sign: only the sine of the angle matters).
    rays.push_back(view.P.leftCols<3>().lu().solve(view.point.homogeneous()).normalized());
  }
  std::pair<int, int> best(0, 1);
  double best_sine = -1.0;
  for (size_t i = 0; i < rays.size(); ++i) {
    for (size_t j = i + 1; j < rays.size(); ++j) {
      const double sine = rays[i].cross(rays[j]).norm();
      if (sine > best_sine) best_sine = sine, best = {static_cast<int>(i), static_cast<int>(j)};
    }
  }
  return best;
}

PointTriangulation TriangulatePointTwoView(const std::vector<PointObservation>& views) {
  thread_local PointProblem problem;
  PointTriangulation result;
  if (views.size() != 2) {
    result.message = "two-view correction needs exactly 2 views, got " + std::to_string(views.size());
    return result;
  }
  result.status = BuildPointProblem(views, &problem, &result.message);
  if (result.status != PointTriangulationStatus::kOk) return result;
  return TriangulatePointTwoView(views, problem, nullptr);
}

}  // namespace plucker
