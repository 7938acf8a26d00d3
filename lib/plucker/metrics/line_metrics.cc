#include "plucker/metrics/line_metrics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "plucker/triangulation/klein.h"
#include "plucker/triangulation/plucker_correction.h"

namespace plucker {

namespace {

// |u| or |v| below this (at unit norm) counts as zero: Eq. (75) applies.
constexpr double kZeroPart = 1e-12;

Vector6d OnUnitKlein(const PluckerLine& line) { return LinaCorrection(line.coords()); }

struct OrthogonalRepresentation {
  Eigen::Matrix3d R;
  Eigen::Matrix2d W;
};

OrthogonalRepresentation Orthogonal(const Vector6d& L) {
  const Eigen::Vector3d u = L.head<3>();
  const Eigen::Vector3d v = L.tail<3>();
  const double nu = u.norm();
  const double nv = v.norm();
  OrthogonalRepresentation rep;
  if (nu < kZeroPart) {  // through the origin
    const Eigen::Vector3d d = v / nv;
    rep.R = 2.0 * d * d.transpose() - Eigen::Matrix3d::Identity();
    rep.W << 0.0, -1.0, 1.0, 0.0;
  } else if (nv < kZeroPart) {  // at infinity
    const Eigen::Vector3d n = u / nu;
    rep.R = 2.0 * n * n.transpose() - Eigen::Matrix3d::Identity();
    rep.W.setIdentity();
  } else {
    const Eigen::Vector3d w = u.cross(v);
    rep.R << u / nu, v / nv, w / w.norm();
    rep.W << nu, -nv, nv, nu;
  }
  return rep;
}

// Eqs. (83)–(85). The angles are taken with atan2 of (sin, cos) rather than arccos of the trace, which
// would lose half the digits near zero (arccos(1 − ε) ≈ √(2ε)).
double AngularDistance(const OrthogonalRepresentation& x, const OrthogonalRepresentation& y) {
  const Eigen::Matrix3d r = x.R * y.R.transpose();
  const Eigen::Vector3d axis(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  const double angle3 = std::atan2(0.5 * axis.norm(), 0.5 * (r.trace() - 1.0));
  const Eigen::Matrix2d w = x.W * y.W.transpose();
  const double angle2 = std::abs(std::atan2(0.5 * (w(1, 0) - w(0, 1)), 0.5 * w.trace()));
  return angle3 + angle2;
}

// Integrand of Eq. (97) without the √2 factor.
double QrIntegrand(double t, double a, double b) {
  const double fa = (a > 0.0) ? a / ((t * t + a) * (t * t + a)) : 0.0;
  const double fb = (b > 0.0) ? b / ((t * t + b) * (t * t + b)) : 0.0;
  return std::sqrt(fa + fb);
}

// Gauss–Kronrod 7/15 on [lo, hi]: the Kronrod estimate and |Kronrod − Gauss| as its error.
void GaussKronrod15(double lo, double hi, double a, double b, double* value, double* error) {
  static const double xk[8] = {0.991455371120812639, 0.949107912342758525, 0.864864423359769073, 0.741531185599394440,
                               0.586087235467691130, 0.405845151377397167, 0.207784955007898468, 0.000000000000000000};
  static const double wk[8] = {0.022935322010529225, 0.063092092629978553, 0.104790010322250184, 0.140653259715525919,
                               0.169004726639267903, 0.190350578064785410, 0.204432940075298892, 0.209482141084727828};
  static const double wg[4] = {0.129484966168869693, 0.279705391489276668, 0.381830050505118945, 0.417959183673469388};
  const double center = 0.5 * (lo + hi);
  const double half = 0.5 * (hi - lo);
  const double fc = QrIntegrand(center, a, b);
  double kronrod = wk[7] * fc;
  double gauss = wg[3] * fc;
  for (int i = 0; i < 7; ++i) {
    const double f = QrIntegrand(center - half * xk[i], a, b) + QrIntegrand(center + half * xk[i], a, b);
    kronrod += wk[i] * f;
    if (i % 2 == 1) gauss += wg[i / 2] * f;
  }
  *value = kronrod * half;
  *error = std::abs((kronrod - gauss) * half);
}

double AdaptiveIntegral(double lo, double hi, double a, double b, double tolerance, int depth) {
  double value;
  double error;
  GaussKronrod15(lo, hi, a, b, &value, &error);
  if (error <= tolerance || depth >= 50) return value;
  const double mid = 0.5 * (lo + hi);
  return AdaptiveIntegral(lo, mid, a, b, 0.5 * tolerance, depth + 1) +
         AdaptiveIntegral(mid, hi, a, b, 0.5 * tolerance, depth + 1);
}

// d_K(X0, X1) of Eq. (97) for unit Klein points.
double KleinChordLength(const Vector6d& x0, const Vector6d& x1) {
  // With Δ = X1 − X0 and Σ = X1 + X0, X0 and X1 unit and on the quadric: 1 − X0ᵀX1 = |Δ|²/2 and
  // X0ᵀKX1 = −ΔᵀKΔ/2 = ΣᵀKΣ/2, so
  //   q± = 1 − (X0ᵀX1 ± X0ᵀKX1) = |Δu ± Δv|²/2   and   2 − q± = |Σu ± Σv|²/2,
  // and Eq. (98)'s parameter (2 − q)/(4q) is the ratio of the two, each free of cancellation. (Taking
  // 2 − q by subtraction rounds it to 0 when q is within an ulp of 2 — on the chord between a line and
  // the negative of a line within ~2e-8 of it — which turned that branch's length, really ≈ π, into 0.)
  const Vector6d delta = x1 - x0;
  const Vector6d sum = x1 + x0;
  const double q_plus = 0.5 * (delta.head<3>() + delta.tail<3>()).squaredNorm();
  const double q_minus = 0.5 * (delta.head<3>() - delta.tail<3>()).squaredNorm();
  const double p_plus = 0.5 * (sum.head<3>() + sum.tail<3>()).squaredNorm();
  const double p_minus = 0.5 * (sum.head<3>() - sum.tail<3>()).squaredNorm();
  if (KleinProduct(x0, x1) == 0.0) {
    // Eq. (80): coplanar lines, the chord stays on K(1); arccos(X0ᵀX1) = 2·asin(|Δ|/2).
    return 2.0 * std::asin(std::min(1.0, 0.5 * delta.norm()));
  }
  // q = 0: that component does not move, and its term vanishes (a → ∞).
  const double a = q_plus > 0.0 ? p_plus / (4.0 * q_plus) : 0.0;
  const double b = q_minus > 0.0 ? p_minus / (4.0 * q_minus) : 0.0;
  // The integrand peaks at t = 0 with widths √a and √b: split there so the quadrature sees each scale.
  double breaks[4] = {0.0, std::min(0.5, std::sqrt(std::min(a, b))), std::min(0.5, std::sqrt(std::max(a, b))), 0.5};
  double total = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (breaks[i + 1] > breaks[i]) total += AdaptiveIntegral(breaks[i], breaks[i + 1], a, b, 1e-14, 0);
  }
  return std::sqrt(2.0) * total;
}

}  // namespace

double EuclideanLineDistance(const PluckerLine& a, const PluckerLine& b) {
  const Vector6d x = OnUnitKlein(a);
  const Vector6d y = OnUnitKlein(b);
  return std::min((x - y).norm(), (x + y).norm());
}

double OrthogonalLineDistance(const PluckerLine& a, const PluckerLine& b) {
  const Vector6d x = OnUnitKlein(a);
  const Vector6d y = OnUnitKlein(b);
  const OrthogonalRepresentation rx = Orthogonal(x);
  return std::min(AngularDistance(rx, Orthogonal(y)), AngularDistance(rx, Orthogonal(-y)));
}

double QuasiRiemannianLineDistance(const PluckerLine& a, const PluckerLine& b) {
  const Vector6d x = OnUnitKlein(a);
  Vector6d y = OnUnitKlein(b);
  // The shorter chord first. A chord's projection is a curve on the unit sphere between its ends, so
  // its length is at least their great-circle distance 2·asin(|X1 − X0|/2): the other sign is evaluated
  // only when that bound does not already rule it out (for nearby lines it is ≈ π).
  if (x.dot(y) < 0.0) y = -y;
  const double shorter = KleinChordLength(x, y);
  const double other_bound = 2.0 * std::asin(std::min(1.0, 0.5 * (x + y).norm()));
  if (other_bound >= shorter) return shorter;
  return std::min(shorter, KleinChordLength(x, -y));
}

}  // namespace plucker
