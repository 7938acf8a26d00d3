#include "plucker/geometry/segment_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plucker {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The interval {t : a·t² + 2b·t + c ≤ 0} (a ≥ 0), possibly unbounded; false if empty.
bool QuadraticBelowZero(double a, double b, double c, double* lo, double* hi) {
  if (a > 0.0) {
    const double discriminant = b * b - a * c;
    if (discriminant < 0.0) return false;
    // Stable roots: q = −(b + sign(b)·√D), roots q/a and c/q.
    const double q = -(b + std::copysign(std::sqrt(discriminant), b));
    if (q == 0.0) {  // b = 0 and D = 0: the double root t = 0, reached only when c = 0
      *lo = *hi = 0.0;
      return true;
    }
    const double r1 = q / a, r2 = c / q;
    *lo = std::min(r1, r2);
    *hi = std::max(r1, r2);
    return true;
  }
  // Linear: 2b·t + c ≤ 0.
  if (b == 0.0) {
    if (c > 0.0) return false;
    *lo = -kInfinity;
    *hi = kInfinity;
    return true;
  }
  const double root = -c / (2.0 * b);
  *lo = b > 0.0 ? -kInfinity : root;
  *hi = b > 0.0 ? root : kInfinity;
  return true;
}

// Parameters of a1 + t·u within τ of the point c.
bool WithinBall(const Eigen::Vector3d& a1, const Eigen::Vector3d& u, const Eigen::Vector3d& c, double tau, double* lo,
                double* hi) {
  const Eigen::Vector3d w = a1 - c;
  return QuadraticBelowZero(u.squaredNorm(), u.dot(w), w.squaredNorm() - tau * tau, lo, hi);
}

}  // namespace

double PointSegmentDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d d = p2 - p1;
  const double length_sq = d.squaredNorm();
  if (length_sq == 0.0) return (x - p1).norm();
  const double t = std::clamp((x - p1).dot(d) / length_sq, 0.0, 1.0);
  return (x - (p1 + t * d)).norm();
}

bool ParametersWithin(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, const Eigen::Vector3d& b1,
                      const Eigen::Vector3d& b2, double tau, double* t0, double* t1) {
  if (!(tau >= 0.0)) return false;
  const Eigen::Vector3d u = a2 - a1;
  double lo = kInfinity, hi = -kInfinity;
  auto add = [&](double l, double h) {
    l = std::max(l, 0.0);
    h = std::min(h, 1.0);
    if (l > h) return;
    lo = std::min(lo, l);
    hi = std::max(hi, h);
  };
  double l, h;
  if (WithinBall(a1, u, b1, tau, &l, &h)) add(l, h);
  if (WithinBall(a1, u, b2, tau, &l, &h)) add(l, h);
  const Eigen::Vector3d v = b2 - b1;
  const double length = v.norm();
  if (length > 0.0) {
    // The cylinder of radius τ around b's line, between the planes through b1 and b2 normal to it.
    const Eigen::Vector3d e = v / length;
    const Eigen::Vector3d w = a1 - b1;
    const Eigen::Vector3d u_perp = u - u.dot(e) * e, w_perp = w - w.dot(e) * e;
    if (QuadraticBelowZero(u_perp.squaredNorm(), u_perp.dot(w_perp), w_perp.squaredNorm() - tau * tau, &l, &h)) {
      // Along b: s(t) = w·e + t·(u·e) ∈ [0, length].
      const double s0 = w.dot(e), ds = u.dot(e);
      if (ds != 0.0) {
        const double ta = (0.0 - s0) / ds, tb = (length - s0) / ds;
        add(std::max(l, std::min(ta, tb)), std::min(h, std::max(ta, tb)));
      } else if (s0 >= 0.0 && s0 <= length) {
        add(l, h);
      }
    }
  }
  if (lo > hi) return false;
  if (u.squaredNorm() == 0.0) lo = hi = 0.0;  // a is a point: within or not, no extent
  *t0 = lo;
  *t1 = hi;
  return true;
}

bool BallParametersWithin(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, const Eigen::Vector3d& c, double tau,
                          double* t0, double* t1) {
  if (!(tau >= 0.0)) return false;
  const Eigen::Vector3d u = a2 - a1;
  double lo = 0.0, hi = 0.0;
  if (!WithinBall(a1, u, c, tau, &lo, &hi)) return false;
  lo = std::max(lo, 0.0);
  hi = std::min(hi, 1.0);
  if (lo > hi) return false;
  if (u.squaredNorm() == 0.0) lo = hi = 0.0;
  *t0 = lo;
  *t1 = hi;
  return true;
}

}  // namespace plucker
