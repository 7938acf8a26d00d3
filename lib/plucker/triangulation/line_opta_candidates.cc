#include "plucker/triangulation/line_opta_candidates.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "plucker/triangulation/klein.h"

namespace plucker {

namespace {

using Coefficients = Eigen::Matrix4d;  // c(i, j) multiplies s^i t^j

// G(s,t) = det(B − diag(s,s,s,t,t,t)) = Σ over index sets I of det(B restricted to the complement of
// I) · Π_{i∈I}(−shift_i): the expansion of a determinant in its diagonal.
Coefficients DeterminantCoefficients(const Matrix6d& B) {
  Coefficients g = Coefficients::Zero();
  for (int removed = 0; removed < 64; ++removed) {
    int keep[6];
    int n = 0;
    int count_s = 0;
    int count_t = 0;
    for (int i = 0; i < 6; ++i) {
      if (removed & (1 << i)) {
        (i < 3 ? count_s : count_t) += 1;
      } else {
        keep[n++] = i;
      }
    }
    double minor = 1.0;
    if (n > 0) {
      Eigen::MatrixXd sub(n, n);
      for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) sub(r, c) = B(keep[r], keep[c]);
      }
      minor = sub.determinant();
    }
    const double sign = ((count_s + count_t) % 2 == 0) ? 1.0 : -1.0;
    g(count_s, count_t) += sign * minor;
  }
  return g;
}

// Real roots of c3 t³ + c2 t² + c1 t + c0 (lower degree when leading terms vanish).
std::vector<double> RealCubicRoots(const Eigen::Vector4d& coeffs) {
  int degree = 3;
  const double scale = coeffs.cwiseAbs().maxCoeff();
  while (degree > 0 && std::abs(coeffs(degree)) <= 1e-13 * scale) --degree;
  std::vector<double> roots;
  if (degree == 0) return roots;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(degree, degree);
  for (int i = 0; i < degree; ++i) companion(0, i) = -coeffs(degree - 1 - i) / coeffs(degree);
  for (int i = 1; i < degree; ++i) companion(i, i - 1) = 1.0;
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(companion, false);
  for (int i = 0; i < degree; ++i) {
    const std::complex<double> r = eigen.eigenvalues()(i);
    if (std::abs(r.imag()) <= 1e-3 * (1.0 + std::abs(r.real()))) roots.push_back(r.real());
  }
  return roots;
}

// Real roots s of det(S0 + s S1 + s² S2 + s³ S3) = 0, S_k the Sylvester matrices (in t) of G and H.
std::vector<double> ResultantRoots(const Coefficients& g, const Coefficients& h) {
  Eigen::Matrix<double, 6, 6> S[4];
  for (int k = 0; k < 4; ++k) {
    S[k].setZero();
    for (int row = 0; row < 3; ++row) {
      for (int j = 0; j < 4; ++j) {
        // Row `row` holds t-coefficients from t³ down to t⁰ shifted right by `row`.
        S[k](row, row + 3 - j) = g(k, j);
        S[k](row + 3, row + 3 - j) = h(k, j);
      }
    }
  }
  // Companion linearisation: z = (x, s x, s² x).
  Eigen::MatrixXd left = Eigen::MatrixXd::Zero(18, 18);
  Eigen::MatrixXd right = Eigen::MatrixXd::Zero(18, 18);
  left.block(0, 6, 6, 6).setIdentity();
  left.block(6, 12, 6, 6).setIdentity();
  left.block(12, 0, 6, 6) = -S[0];
  left.block(12, 6, 6, 6) = -S[1];
  left.block(12, 12, 6, 6) = -S[2];
  right.block(0, 0, 12, 12).setIdentity();
  right.block(12, 12, 6, 6) = S[3];
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> solver(left, right, false);
  std::vector<double> roots;
  for (int i = 0; i < 18; ++i) {
    const std::complex<double> alpha = solver.alphas()(i);
    const double beta = solver.betas()(i);
    if (std::abs(beta) < 1e-14 * (1.0 + std::abs(alpha))) continue;  // infinite root
    const std::complex<double> r = alpha / beta;
    if (std::abs(r.imag()) <= 1e-3 * (1.0 + std::abs(r.real()))) roots.push_back(r.real());
  }
  return roots;
}

// Newton on F(L, α, β) = [(A − αK − βI)L; ½LᵀKL; ½(LᵀL − 1)]; true if it converges.
bool PolishStationaryPoint(const Matrix6d& A, OptaCandidate* point) {
  const Matrix6d K = KleinMatrix();
  Eigen::Matrix<double, 8, 1> z;
  z << point->line, point->alpha, point->beta;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Vector6d L = z.head<6>();
    const Matrix6d M = A - z(6) * K - z(7) * Matrix6d::Identity();
    Eigen::Matrix<double, 8, 1> F;
    F << M * L, 0.5 * L.dot(K * L), 0.5 * (L.squaredNorm() - 1.0);
    if (F.norm() < 1e-15) break;
    Eigen::Matrix<double, 8, 8> J = Eigen::Matrix<double, 8, 8>::Zero();
    J.topLeftCorner<6, 6>() = M;
    J.block<6, 1>(0, 6) = -K * L;
    J.block<6, 1>(0, 7) = -L;
    J.block<1, 6>(6, 0) = (K * L).transpose();
    J.block<1, 6>(7, 0) = L.transpose();
    z -= J.fullPivLu().solve(F);
    if (!z.allFinite()) return false;
  }
  const Vector6d L = z.head<6>().normalized();
  const Matrix6d M = A - z(6) * K - z(7) * Matrix6d::Identity();
  if ((M * L).norm() > 1e-9 || std::abs(L.dot(K * L)) > 1e-9) return false;
  point->line = L;
  point->alpha = z(6);
  point->beta = L.dot(A * L);
  return true;
}

// At a crossing of two eigenvalue branches of A − αK (a singular point of G, where A − αK − βI has a
// two-dimensional null space) the Lagrange system's Jacobian is singular and Newton stalls; the
// resultant also has a double root there, which the eigensolver returns only to ~√ε. Such points are
// refined on their own: the crossing α* minimises the gap λ_{k+1}(α) − λ_k(α), a V-shaped function
// near it (ternary search), and the stationary lines are the Klein points of the two-dimensional
// eigenspace at α*. They matter: the optimum sits at such a crossing whenever λ_min of the dual is
// double (rank-deficient A, or the kink of g).
void AddCrossingCandidates(const Matrix6d& A, double alpha_seed, double beta_seed, std::vector<OptaCandidate>* out) {
  const Matrix6d K = KleinMatrix();
  auto eigen_at = [&](double alpha) { return Eigen::SelfAdjointEigenSolver<Matrix6d>(A - alpha * K); };
  auto nearest_pair = [&](const Eigen::SelfAdjointEigenSolver<Matrix6d>& e) {
    Eigen::Index k;
    (e.eigenvalues().array() - beta_seed).abs().minCoeff(&k);
    // The pair (k, k+1) or (k−1, k) with the smaller gap.
    if (k == 5) return 4;
    if (k == 0) return 0;
    const double up = e.eigenvalues()(k + 1) - e.eigenvalues()(k);
    const double down = e.eigenvalues()(k) - e.eigenvalues()(k - 1);
    return static_cast<int>(up < down ? k : k - 1);
  };
  const auto seed_eigen = eigen_at(alpha_seed);
  const int pair = nearest_pair(seed_eigen);
  // Only a near-double eigenvalue at the seed can hide a crossing (A is at trace 1 here).
  if (seed_eigen.eigenvalues()(pair + 1) - seed_eigen.eigenvalues()(pair) > 1e-4) return;
  auto gap = [&](double alpha) {
    const auto e = eigen_at(alpha);
    return e.eigenvalues()(pair + 1) - e.eigenvalues()(pair);
  };
  double lo = alpha_seed - 1e-5;
  double hi = alpha_seed + 1e-5;
  for (int iteration = 0; iteration < 100 && hi - lo > 1e-17; ++iteration) {
    const double m1 = lo + (hi - lo) / 3.0;
    const double m2 = hi - (hi - lo) / 3.0;
    if (gap(m1) < gap(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  const double alpha = 0.5 * (lo + hi);
  const auto e = eigen_at(alpha);
  if (e.eigenvalues()(pair + 1) - e.eigenvalues()(pair) > 1e-9) return;  // an avoided crossing
  const Vector6d v0 = e.eigenvectors().col(pair);
  const Vector6d v1 = e.eigenvectors().col(pair + 1);
  const double q00 = KleinProduct(v0, v0);
  const double q01 = KleinProduct(v0, v1);
  const double q11 = KleinProduct(v1, v1);
  // (cos θ, sin θ) with q00 cos² + 2 q01 cos sin + q11 sin² = 0: two lines (up to sign), or none.
  const double disc = q01 * q01 - q00 * q11;
  if (disc < 0.0) return;
  for (double root : {-q01 + std::sqrt(disc), -q01 - std::sqrt(disc)}) {
    // Solve in the form tan θ = root / q11 or, if q11 ≈ 0, cot θ = q11 / root.
    Vector6d L = (std::abs(q11) > std::abs(root)) ? Vector6d(q11 * v0 + root * v1)
                                                  : Vector6d(v0 + (root != 0.0 ? q11 / root : 0.0) * v1);
    if (std::abs(q11) <= std::abs(root) && root == 0.0) L = v1;
    L.normalize();
    OptaCandidate c;
    c.line = L;
    c.alpha = alpha;
    c.beta = L.dot(A * L);
    const double residual = ((A - alpha * K - c.beta * Matrix6d::Identity()) * L).norm();
    if (residual < 1e-9 && std::abs(KleinProduct(L, L)) < 1e-9) out->push_back(c);
  }
}

bool IsKnown(const std::vector<OptaCandidate>& known, const OptaCandidate& c) {
  for (const OptaCandidate& k : known) {
    if (std::abs(std::abs(k.line.dot(c.line)) - 1.0) < 1e-9 && std::abs(k.alpha - c.alpha) < 1e-7) {
      return true;
    }
  }
  return false;
}

}  // namespace

OptaCandidates EnumerateOptaCandidates(const Matrix6d& A_in) {
  OptaCandidates out;
  const double scale = A_in.trace();
  if (!(scale > 0.0) || !A_in.allFinite()) {
    out.message = "A must be finite with a positive trace";
    return out;
  }
  // Work at trace 1 so that s and t are O(1).
  const Matrix6d A = A_in / scale;
  const Matrix6d K = KleinMatrix();
  Matrix6d Q;
  Q << Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(),
      -Eigen::Matrix3d::Identity();
  Q /= std::sqrt(2.0);
  const Matrix6d B = Q * A * Q;
  const Coefficients g = DeterminantCoefficients(B);
  Coefficients h = Coefficients::Zero();  // ∂G/∂s − ∂G/∂t
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (i < 3) h(i, j) += (i + 1) * g(i + 1, j);
      if (j < 3) h(i, j) -= (j + 1) * g(i, j + 1);
    }
  }

  for (double s : ResultantRoots(g, h)) {
    Eigen::Vector4d cubic;
    for (int j = 0; j < 4; ++j) {
      cubic(j) = g(0, j) + s * (g(1, j) + s * (g(2, j) + s * g(3, j)));
    }
    for (double t : RealCubicRoots(cubic)) {
      OptaCandidate c;
      c.alpha = 0.5 * (s - t);
      c.beta = 0.5 * (s + t);
      // Seed L with the eigenvector of A − αK whose eigenvalue is nearest β.
      const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(A - c.alpha * K);
      Eigen::Index nearest;
      (eigen.eigenvalues().array() - c.beta).abs().minCoeff(&nearest);
      c.line = eigen.eigenvectors().col(nearest);
      std::vector<OptaCandidate> found;
      const OptaCandidate seed = c;
      if (PolishStationaryPoint(A, &c)) found.push_back(c);
      AddCrossingCandidates(A, seed.alpha, seed.beta, &found);
      for (const OptaCandidate& f : found) {
        if (!IsKnown(out.candidates, f)) out.candidates.push_back(f);
      }
    }
  }
  // Extra Newton seeds on a grid of α over the range that holds every stationary point
  // (|α| ≤ λ_max − λ_min ≤ 1 at trace 1), one per eigenpair: they catch roots that the resultant's
  // eigensolver returns poorly (clustered or nearly double). Seeds can only add verified points.
  for (int step = 0; step <= 16; ++step) {
    const double alpha = -1.0 + step / 8.0;
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(A - alpha * K);
    for (int j = 0; j < 6; ++j) {
      OptaCandidate c;
      c.alpha = alpha;
      c.beta = eigen.eigenvalues()(j);
      c.line = eigen.eigenvectors().col(j);
      if (PolishStationaryPoint(A, &c) && !IsKnown(out.candidates, c)) out.candidates.push_back(c);
    }
  }
  for (OptaCandidate& c : out.candidates) {
    c.alpha *= scale;
    c.beta *= scale;
  }
  out.ok = !out.candidates.empty();
  if (!out.ok) out.message = "no real stationary point found";
  return out;
}

const OptaCandidate& SelectBestCandidate(const OptaCandidates& candidates) {
  return *std::min_element(candidates.candidates.begin(), candidates.candidates.end(),
                           [](const OptaCandidate& a, const OptaCandidate& b) { return a.beta < b.beta; });
}

LineTriangulation TriangulateLineOptaEnumerate(const std::vector<LineObservation>& views) {
  return TriangulateLineOptaEnumerate(views, LineTriangulationOptions());
}

LineTriangulation TriangulateLineOptaEnumerate(const std::vector<LineObservation>& views,
                                               const LineTriangulationOptions& options) {
  return TriangulateWith(views, options, [](const AlgebraicLineProblem& problem) {
    const OptaCandidates candidates = EnumerateOptaCandidates(problem.A);
    if (!candidates.ok) {
      LineTriangulation failed;
      failed.status = TriangulationStatus::kFailed;
      failed.message = "opta-enum: " + candidates.message;
      return failed;
    }
    LineTriangulation result = MakeLineTriangulation(problem, SelectBestCandidate(candidates).line);
    result.iterations = static_cast<int>(candidates.candidates.size());
    return result;
  });
}

}  // namespace plucker
