#include "plucker/ceres/line_ml.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <mutex>

#include "plucker/ceres/cost_functions.h"
#include "plucker/ceres/orthonormal_line_manifold.h"
#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/line_opta.h"

namespace plucker {
namespace {

using Matrix4d = Eigen::Matrix4d;
using Vector4d = Eigen::Vector4d;
using Matrix64 = Eigen::Matrix<double, 6, 4>;

// One view in the line block's frame, reduced to what the cost needs. With e = l·x̃ the algebraic
// distance of a measured point x̃ = (x, y, 1) and N = |(l₀, l₁)|, the view's cost is Σ e²/N² = lᵀSl/N²
// with S = Σ x̃x̃ᵀ, and since ∂r/∂l = M x̃ the Gauss–Newton sums Σ ∂r ∂rᵀ and Σ r ∂r are M S Mᵀ and M S l / N, with
// M = (I − (l₀, l₁, 0)ᵀ lᵀ / N²) / N: so one iteration costs O(views), not O(points). The points are
// taken relative to their centroid c (and l to l' = (l₀, l₁, l₂ + l₀c_x + l₁c_y), folded into the
// projection matrix), which keeps lᵀSl free of cancellation to ~(segment length / residual)² ε.
struct MlView {
  Matrix36d line_projection;  // centred: l' = C·𝓛·L
  Eigen::Matrix3d scatter;    // Σ (x − c, y − c, 1)(…)ᵀ
};

MlView MakeMlView(const Matrix36d& line_projection, const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& x : points) centroid += x;
  centroid /= static_cast<double>(points.size());
  MlView view;
  view.line_projection = line_projection;
  view.line_projection.row(2) += centroid.x() * line_projection.row(0) + centroid.y() * line_projection.row(1);
  // Scalar sums (the 3×3 accumulation through memory was this function's bottleneck).
  double xx = 0.0, xy = 0.0, yy = 0.0, sx = 0.0, sy = 0.0;
  for (const Eigen::Vector2d& p : points) {
    const double dx = p.x() - centroid.x(), dy = p.y() - centroid.y();
    xx += dx * dx;
    xy += dx * dy;
    yy += dy * dy;
    sx += dx;
    sy += dy;
  }
  view.scatter << xx, xy, sx, xy, yy, sy, sx, sy, static_cast<double>(points.size());
  return view;
}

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

// ½ Σ r² with r = (l·x̃)/|l₀₁| over every measured point; false if a view's image line is undefined
// (the line passes through its centre).
bool Cost(const std::vector<MlView>& views, const Vector6d& L, double* cost) {
  double sum = 0.0;
  for (const MlView& view : views) {
    const Eigen::Vector3d l = view.line_projection * L;
    const double norm2 = l(0) * l(0) + l(1) * l(1);
    if (!(norm2 > 0.0)) return false;
    sum += l.dot(view.scatter * l) / norm2;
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
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
    M.row(0) -= (l(0) / norm2) * l.transpose();
    M.row(1) -= (l(1) / norm2) * l.transpose();
    M *= inv_norm;
    const Eigen::Vector3d Sl = view.scatter * l;
    sum += l.dot(Sl) / norm2;
    const Eigen::Matrix<double, 3, 4> dl = view.line_projection * dL;
    const Eigen::Matrix<double, 3, 4> Mdl = M.transpose() * dl;  // ∂r/∂δ = x̃ᵀ·Mᵀ·dl per point
    *g += Mdl.transpose() * (Sl * inv_norm);
    *H += Mdl.transpose() * view.scatter * Mdl;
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
      outcome.final_cost = trial_cost;
      // Ceres' order: the function tolerance is checked before the next linearisation.
      if (relative_decrease <= options.function_tolerance) break;
      if (!Linearize(views, *line, &cost, &g, &H)) {
        outcome.ok = false;
        return outcome;
      }
      radius = std::min(1e16, radius / std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)));
      decrease_factor = 2.0;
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
  result.start.status = BuildAlgebraicLineProblem(views, options.triangulation, &problem, &result.start.message);
  if (result.start.status != TriangulationStatus::kOk) {
    result.triangulation = result.start;
    return result;
  }
  // OPTa (the two-view solution with two views) on the problem already built, kept clear of the camera
  // centres and of the path of collinear centres (line_centre_guard.h).
  result.start = CheckAgainstCameraCenters(views, problem, TriangulateLineOpta(problem));
  if (result.start.ok() && options.start.has_value()) {
    result.start = MakeLineTriangulation(problem, problem.ToNormalized(*options.start).coords());
  }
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
    ml_views.push_back(MakeMlView(LineProjectionMatrix(view.P * world_from_anchor), view.points));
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
  refined.note = result.start.note;
  result.final_cost = outcome.final_cost;
  result.triangulation = refined;
  return result;
}

LineTriangulation TriangulateLineMl(const std::vector<LineObservation>& views) {
  return RefineLineMl(views).triangulation;
}

LineTriangulation TriangulateLineMl(const std::vector<LineObservation>& views,
                                    const LineTriangulationOptions& options) {
  LineMlOptions ml;
  ml.triangulation = options;
  return RefineLineMl(views, ml).triangulation;
}

void RegisterCeresLineTriangulators() {
  static std::once_flag once;
  std::call_once(once, [] {
    LineTriangulators().Add("ml", {static_cast<LineTriangulator>(&TriangulateLineMl),
                                   static_cast<ConfigurableLineTriangulator>(&TriangulateLineMl)});
  });
}

LineTriangulator FindLineTriangulatorWithCeres(const std::string& name) {
  RegisterCeresLineTriangulators();
  return FindLineTriangulator(name);
}

ConfigurableLineTriangulator FindConfigurableLineTriangulatorWithCeres(const std::string& name) {
  RegisterCeresLineTriangulators();
  return FindConfigurableLineTriangulator(name);
}

std::vector<std::string> LineTriangulatorNamesWithCeres() {
  RegisterCeresLineTriangulators();
  return LineTriangulatorNames();
}

}  // namespace plucker
