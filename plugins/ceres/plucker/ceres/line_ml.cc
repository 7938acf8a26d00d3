#include "plucker/ceres/line_ml.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "plucker/ceres/cost_functions.h"
#include "plucker/ceres/orthonormal_line_manifold.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/line_opta.h"

namespace plucker {
namespace {

using Matrix4d = Eigen::Matrix4d;
using Vector4d = Eigen::Vector4d;
using Matrix64 = Eigen::Matrix<double, 6, 4>;

// One view in the line block's frame: its line projection matrix and measured points.
struct MlView {
  Matrix36d line_projection;
  const std::vector<Eigen::Vector2d>* points;
};

// The line in orthonormal form: U ∈ SO(3) (as a unit quaternion) and θ, L = (cos θ·U e₁; sin θ·U e₂).
struct OrthonormalLine {
  Eigen::Quaterniond U;
  double theta = 0.0;

  Vector6d Plucker() const {
    const Eigen::Matrix3d R = U.toRotationMatrix();
    Vector6d L;
    L << std::cos(theta) * R.col(0), std::sin(theta) * R.col(1);
    return L;
  }
  // dL/dδ at δ = 0 for the Bartoli–Sturm update U ← U·exp([δ₁₋₃]ₓ), θ ← θ + δ₄ (the update of
  // OrthonormalLineManifold): with u₁, u₂, u₃ the columns of U, c = cos θ, s = sin θ,
  //   dm/dδ = [0, −c·u₃, c·u₂, −s·u₁],   dd/dδ = [s·u₃, 0, −s·u₁, c·u₂].
  Matrix64 Jacobian() const {
    const Eigen::Matrix3d R = U.toRotationMatrix();
    const double c = std::cos(theta), s = std::sin(theta);
    Matrix64 J;
    J.topRows<3>() << Eigen::Vector3d::Zero(), -c * R.col(2), c * R.col(1), -s * R.col(0);
    J.bottomRows<3>() << s * R.col(2), Eigen::Vector3d::Zero(), -s * R.col(0), c * R.col(1);
    return J;
  }
  OrthonormalLine Plus(const Vector4d& delta) const {
    OrthonormalLine next;
    const Eigen::Vector3d w = delta.head<3>();
    const double angle = w.norm();
    const Eigen::Quaterniond step =
        angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle)) : Eigen::Quaterniond::Identity();
    next.U = (U * step).normalized();
    next.theta = theta + delta(3);
    return next;
  }
};

// ½ Σ r² with r = (l·x̃)/|l₀₁|, l = 𝓛·L, over every measured point; false if a view's image line is
// undefined (the line passes through its centre).
bool Cost(const std::vector<MlView>& views, const Vector6d& L, double* cost) {
  double sum = 0.0;
  for (const MlView& view : views) {
    const Eigen::Vector3d l = view.line_projection * L;
    const double norm2 = l(0) * l(0) + l(1) * l(1);
    if (!(norm2 > 0.0)) return false;
    const double inv_norm2 = 1.0 / norm2;
    for (const Eigen::Vector2d& x : *view.points) {
      const double e = l(0) * x.x() + l(1) * x.y() + l(2);
      sum += e * e * inv_norm2;
    }
  }
  *cost = 0.5 * sum;
  return std::isfinite(*cost);
}

// The cost, the gradient g = Jᵀr and the Gauss–Newton matrix H = JᵀJ in the tangent space at `line`.
bool Linearize(const std::vector<MlView>& views, const OrthonormalLine& line, double* cost, Vector4d* g, Matrix4d* H) {
  const Vector6d L = line.Plucker();
  const Matrix64 dL = line.Jacobian();
  double sum = 0.0;
  g->setZero();
  H->setZero();
  for (const MlView& view : views) {
    const Eigen::Vector3d l = view.line_projection * L;
    const double norm2 = l(0) * l(0) + l(1) * l(1);
    if (!(norm2 > 0.0)) return false;
    const double inv_norm = 1.0 / std::sqrt(norm2);
    const Eigen::Matrix<double, 3, 4> dl = view.line_projection * dL;
    // r = e/N with e = l·x̃, N = |l₀₁|: ∂r/∂l = x̃/N − e·(l₀, l₁, 0)/N³. Accumulated per view as
    // Σ ∂r/∂l (3-vectors) so that the 3×4 product is done once per view.
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();  // Σ (∂r/∂l)(∂r/∂l)ᵀ
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();  // Σ r·∂r/∂l
    for (const Eigen::Vector2d& x : *view.points) {
      const double e = l(0) * x.x() + l(1) * x.y() + l(2);
      const double r = e * inv_norm;
      const double k = e * inv_norm * inv_norm * inv_norm;
      const Eigen::Vector3d dr(x.x() * inv_norm - k * l(0), x.y() * inv_norm - k * l(1), inv_norm);
      sum += r * r;
      outer.selfadjointView<Eigen::Lower>().rankUpdate(dr);
      gradient += r * dr;
    }
    outer.triangularView<Eigen::StrictlyUpper>() = outer.transpose();
    *g += dl.transpose() * gradient;
    *H += dl.transpose() * outer * dl;
  }
  *cost = 0.5 * sum;
  return std::isfinite(*cost) && g->allFinite() && H->allFinite();
}

// Levenberg–Marquardt with Ceres' trust-region bookkeeping (radius 1e4, diagonal damping clamped to
// [1e-6, 1e32], radius update by the step quality) and its three stopping rules, so that it stops where
// Ceres' DENSE_QR solve of the same problem did.
struct LmOutcome {
  bool ok = false;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
};

LmOutcome Minimize(const std::vector<MlView>& views, const LineMlOptions& options, OrthonormalLine* line) {
  LmOutcome outcome;
  double cost;
  Vector4d g;
  Matrix4d H;
  if (!Linearize(views, *line, &cost, &g, &H)) return outcome;
  outcome.ok = true;
  outcome.initial_cost = outcome.final_cost = cost;
  double radius = 1e4;
  double decrease_factor = 2.0;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    if (g.lpNorm<Eigen::Infinity>() <= options.gradient_tolerance) break;
    const Vector4d diagonal = H.diagonal().cwiseMax(1e-6).cwiseMin(1e32);
    Matrix4d damped = H;
    damped.diagonal() += diagonal / radius;
    const Eigen::LDLT<Matrix4d> solver(damped);
    const Vector4d delta = solver.solve(-g);
    ++outcome.iterations;
    if (!delta.allFinite()) break;
    // Parameter tolerance: relative to the size of the parameters (unit quaternion and θ).
    const double x_norm = std::sqrt(1.0 + line->theta * line->theta);
    if (delta.norm() <= options.parameter_tolerance * (x_norm + options.parameter_tolerance)) break;
    const OrthonormalLine trial = line->Plus(delta);
    double trial_cost;
    const double model_decrease = -(g.dot(delta) + 0.5 * delta.dot(H * delta));
    if (Cost(views, trial.Plucker(), &trial_cost) && trial_cost < cost && model_decrease > 0.0) {
      const double rho = (cost - trial_cost) / model_decrease;
      const double relative_decrease = (cost - trial_cost) / cost;
      *line = trial;
      if (!Linearize(views, *line, &cost, &g, &H)) {
        outcome.ok = false;
        return outcome;
      }
      outcome.final_cost = cost;
      radius = std::min(1e16, radius / std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)));
      decrease_factor = 2.0;
      if (relative_decrease <= options.function_tolerance) break;
    } else {
      radius /= decrease_factor;
      decrease_factor *= 2.0;
      if (radius < 1e-32) break;
    }
  }
  return outcome;
}

}  // namespace

LineMlResult RefineLineMl(const std::vector<LineObservation>& views, const LineMlOptions& options) {
  LineMlResult result;
  AlgebraicLineProblem problem;
  result.start.status = BuildAlgebraicLineProblem(views, &problem, &result.start.message);
  if (result.start.status != TriangulationStatus::kOk) {
    result.triangulation = result.start;
    return result;
  }
  result.start = TriangulateLineOpta(views);  // the two-view solution with two views
  result.triangulation = result.start;
  if (!result.start.ok()) return result;

  // Frame: X_world = scale·(X_anchor + anchor_origin) + center, X_norm = X_anchor + anchor_origin.
  const PluckerLine start_in_norm = problem.ToNormalized(result.start.line);
  const LineAnchor anchor = MakeLineAnchor(start_in_norm, 1.0);
  const PluckerLine start_in_anchor = LineInAnchorFrame(start_in_norm, anchor);
  Eigen::Matrix4d world_from_anchor = Eigen::Matrix4d::Identity();
  world_from_anchor.topLeftCorner<3, 3>() *= problem.scale;
  world_from_anchor.topRightCorner<3, 1>() = problem.scale * anchor.origin + problem.center;

  double x[kOrthonormalLineAmbientSize];
  if (!PluckerToOrthonormal(start_in_anchor.coords(), x)) return result;
  OrthonormalLine line;
  line.U = Eigen::Quaterniond(x[0], x[1], x[2], x[3]).normalized();
  line.theta = x[4];
  std::vector<MlView> ml_views;
  ml_views.reserve(views.size());
  for (const LineObservation& view : views) {
    ml_views.push_back({LineProjectionMatrix(view.P * world_from_anchor), &view.points});
    result.num_residuals += static_cast<int>(view.points.size());
  }
  const LmOutcome outcome = Minimize(ml_views, options, &line);
  if (!outcome.ok) return result;
  result.initial_cost = outcome.initial_cost;
  result.final_cost = outcome.initial_cost;
  if (!(outcome.final_cost <= outcome.initial_cost)) return result;

  const PluckerLine refined_in_norm = LineInWorldFrame(PluckerLine(line.Plucker()), anchor);
  LineTriangulation refined = MakeLineTriangulation(problem, refined_in_norm.coords());
  if (!refined.ok()) return result;
  refined.iterations = outcome.iterations;
  result.final_cost = outcome.final_cost;
  result.triangulation = refined;
  return result;
}

LineTriangulation TriangulateLineMl(const std::vector<LineObservation>& views) {
  return RefineLineMl(views).triangulation;
}

LineTriangulator FindLineTriangulatorWithCeres(const std::string& name) {
  if (name == "ml") return &TriangulateLineMl;
  return FindLineTriangulator(name);
}

std::vector<std::string> LineTriangulatorNamesWithCeres() {
  std::vector<std::string> names = LineTriangulatorNames();
  names.push_back("ml");
  return names;
}

}  // namespace plucker
