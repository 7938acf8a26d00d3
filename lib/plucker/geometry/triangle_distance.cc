#include "plucker/geometry/triangle_distance.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "plucker/geometry/aabb_tree.h"
#include "plucker/geometry/segment_geometry.h"

namespace plucker {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Eigen::Vector3d ClosestPointOnSegment(const Eigen::Vector3d& x, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d d = p2 - p1;
  const double length_sq = d.squaredNorm();
  if (length_sq == 0.0) return p1;
  return p1 + std::clamp((x - p1).dot(d) / length_sq, 0.0, 1.0) * d;
}

// Collinear to rounding: the sine of the corner at a below 1e-12. Such a triangle is the hull of its
// edges, and its normal is only noise (Ericson's regions would divide by almost nothing, the prism's
// side planes would point anywhere).
bool IsDegenerate(const Eigen::Vector3d& normal, const Eigen::Vector3d& ab, const Eigen::Vector3d& ac) {
  return normal.squaredNorm() <= 1e-24 * ab.squaredNorm() * ac.squaredNorm();
}

// A triangle with no area is the hull of its edges.
Eigen::Vector3d ClosestPointOnEdges(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  Eigen::Vector3d best = ClosestPointOnSegment(x, a, b);
  for (const Eigen::Vector3d& candidate : {ClosestPointOnSegment(x, b, c), ClosestPointOnSegment(x, c, a)}) {
    if ((candidate - x).squaredNorm() < (best - x).squaredNorm()) best = candidate;
  }
  return best;
}

}  // namespace

Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  if (IsDegenerate(ab.cross(ac), ab, ac)) return ClosestPointOnEdges(x, a, b, c);
  // The Voronoi regions of the corners, then of the edges, then the face.
  const Eigen::Vector3d ax = x - a;
  const double d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bx = x - b;
  const double d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cx = x - c;
  const double d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denominator = va + vb + vc;
  const Eigen::Vector3d face = a + (vb / denominator) * ab + (vc / denominator) * ac;
  // A sliver whose area rounds away can still divide by (almost) nothing.
  return face.allFinite() ? face : ClosestPointOnEdges(x, a, b, c);
}

double PointTriangleDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  return (ClosestPointOnTriangle(x, a, b, c) - x).norm();
}

double SegmentSegmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& q1,
                              const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = p2 - p1, d2 = q2 - q1, r = p1 - q1;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a == 0.0 && e == 0.0) return r.norm();
  if (a == 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e == 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denominator = a * e - b * b;  // ≥ 0; 0 for parallel segments
      // Parallel (to rounding): any s works for the infinite lines; start at p1 and let the clamps below
      // move to the overlap's end.
      s = denominator > 1e-14 * a * e ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (q1 + t * d2)).norm();
}

double SegmentTriangleDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Every candidate is the distance of a pair of points, one on each, so the least is the distance as
  // soon as the closest pair is among them (see the header).
  double best = std::min(PointTriangleDistance(p1, a, b, c), PointTriangleDistance(p2, a, b, c));
  best = std::min({best, SegmentSegmentDistance(p1, p2, a, b), SegmentSegmentDistance(p1, p2, b, c),
                   SegmentSegmentDistance(p1, p2, c, a)});
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double h1 = n.dot(p1 - a), h2 = n.dot(p2 - a);
  if (h1 != h2 && ((h1 <= 0.0 && h2 >= 0.0) || (h1 >= 0.0 && h2 <= 0.0))) {
    // The segment crosses the triangle's plane: where it crosses is 0 from the triangle if it meets it.
    const Eigen::Vector3d crossing = p1 + (h1 / (h1 - h2)) * (p2 - p1);
    best = std::min(best, PointTriangleDistance(crossing, a, b, c));
  }
  return best;
}

bool TriangleParametersWithin(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b, const Eigen::Vector3d& c, double tau, double* t0, double* t1) {
  if (!(tau >= 0.0)) return false;
  double lo = kInfinity, hi = -kInfinity;
  const Eigen::Vector3d normal = (b - a).cross(c - a);
  const Eigen::Vector3d u = p2 - p1;
  if (!IsDegenerate(normal, b - a, c - a)) {
    // The prism: the line clipped by five half-spaces alpha + beta·t ≤ 0.
    const Eigen::Vector3d n = normal.normalized();
    double from = 0.0, to = 1.0;
    auto clip = [&](double alpha, double beta) {
      if (beta == 0.0) {
        if (alpha > 0.0) to = -1.0;  // parallel and outside: empty
        return;
      }
      const double root = -alpha / beta;
      if (beta > 0.0) to = std::min(to, root);
      else from = std::max(from, root);
    };
    const double height = n.dot(p1 - a), rise = n.dot(u);
    clip(height - tau, rise);
    clip(-height - tau, -rise);
    for (const auto& [v1, v2] : {std::pair{&a, &b}, std::pair{&b, &c}, std::pair{&c, &a}}) {
      const Eigen::Vector3d inward = n.cross(*v2 - *v1);  // towards the third corner
      clip(-inward.dot(p1 - *v1), -inward.dot(u));
    }
    if (from <= to) {
      lo = from;
      hi = to;
    }
  }
  double l = 0.0, h = 0.0;
  for (const auto& [e1, e2] : {std::pair{&a, &b}, std::pair{&b, &c}, std::pair{&c, &a}}) {
    // An edge's capsule lies in the edge's box grown by τ: where the segment's stretch through that box
    // is inside the hull found so far (mostly the prism's), the capsule cannot widen it.
    const Box3 box{e1->cwiseMin(*e2), e1->cwiseMax(*e2)};
    if (!box.Clip(p1, u, tau, &l, &h) || (lo <= l && h <= hi)) continue;
    if (ParametersWithin(p1, p2, *e1, *e2, tau, &l, &h)) {
      lo = std::min(lo, l);
      hi = std::max(hi, h);
    }
  }
  if (lo > hi) return false;
  if (u.squaredNorm() == 0.0) lo = hi = 0.0;
  *t0 = lo;
  *t1 = hi;
  return true;
}

}  // namespace plucker
