#include "plucker/triangulation/point_ml.h"

#include <Eigen/Dense>
#include <cmath>

#include "plucker/triangulation/point_problem.h"

namespace plucker {

namespace {

constexpr int kMaxGaussNewtonIterations = 100;
constexpr double kRelativeTolerance = 1e-15;

// Σ_k |π(P_k X) − x_k|², and optionally the Gauss–Newton system JᵀJ, Jᵀr.
double Cost(const PointProblem& problem, const Eigen::Vector3d& x, Eigen::Matrix3d* jtj, Eigen::Vector3d* jtr) {
  double cost = 0.0;
  if (jtj != nullptr) {
    jtj->setZero();
    jtr->setZero();
  }
  const Eigen::Vector4d xh = x.homogeneous();
  for (int k = 0; k < problem.num_views; ++k) {
    const Matrix34d& p = problem.cameras[k];
    const Eigen::Vector3d h = p * xh;
    const double inv_w = 1.0 / h(2);
    const Eigen::Vector2d proj = h.head<2>() * inv_w;
    const Eigen::Vector2d r = proj - problem.points[k].head<2>();
    cost += r.squaredNorm();
    if (jtj != nullptr) {
      const Eigen::Matrix<double, 2, 3> j = (p.topLeftCorner<2, 3>() - proj * p.block<1, 3>(2, 0)) * inv_w;
      jtj->noalias() += j.transpose() * j;
      jtr->noalias() += j.transpose() * r;
    }
  }
  return cost;
}

}  // namespace

PointTriangulation TriangulatePointMl(const std::vector<PointObservation>& views) {
  thread_local PointProblem problem;
  PointTriangulation result;
  result.status = BuildPointProblem(views, &problem, &result.message);
  if (result.status != PointTriangulationStatus::kOk) return result;
  const Eigen::Vector4d start = LinearPointInNorm(problem, problem.points);
  if (!(std::abs(start(3)) > 1e-9 * start.head<3>().norm())) {
    // No finite start: report the linear solution (at infinity) as it is.
    FinishPointTriangulation(views, problem, start, &result);
    return result;
  }
  Eigen::Vector3d x = start.head<3>() / start(3);
  Eigen::Matrix3d jtj;
  Eigen::Vector3d jtr;
  double cost = Cost(problem, x, &jtj, &jtr);
  double lambda = 1e-6;
  int iteration = 0;
  while (iteration < kMaxGaussNewtonIterations) {
    ++iteration;
    Eigen::Matrix3d a = jtj;
    a.diagonal() *= 1.0 + lambda;
    const Eigen::Vector3d step = a.ldlt().solve(-jtr);
    // A step at rounding level: the gradient vanishes to working precision.
    if (!(step.norm() > 1e-12 * (1.0 + x.norm()))) break;
    const Eigen::Vector3d candidate = x + step;
    const double new_cost = Cost(problem, candidate, nullptr, nullptr);
    if (std::isfinite(new_cost) && new_cost <= cost) {
      const double decrease = cost - new_cost;
      x = candidate;
      cost = Cost(problem, x, &jtj, &jtr);
      lambda = std::max(lambda * 0.1, 1e-12);
      if (decrease <= kRelativeTolerance * cost) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e12) break;  // no descent left at working precision: a minimum
    }
  }
  FinishPointTriangulation(views, problem, x.homogeneous(), &result);
  result.iterations = iteration;
  result.scaled_error = cost;
  return result;
}

}  // namespace plucker
