#include "plucker/geometry/triangle_distance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <random>

#include "plucker/geometry/segment_geometry.h"

namespace plucker {
namespace {

using Eigen::Vector3d;

Vector3d RandomPoint(std::mt19937_64* rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return Vector3d(u(*rng), u(*rng), u(*rng));
}

// Independent of Ericson's Voronoi regions: the distance to the plane where x projects inside the
// triangle (sign tests on the projection), else the least distance to the three edges.
double ReferencePointTriangle(const Vector3d& x, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const double edges =
      std::min({PointSegmentDistance(x, a, b), PointSegmentDistance(x, b, c), PointSegmentDistance(x, c, a)});
  const Vector3d normal = (b - a).cross(c - a);
  // Collinear (to rounding): the triangle is its edges, and the normal only noise.
  if (normal.norm() <= 1e-12 * (b - a).norm() * (c - a).norm()) return edges;
  const Vector3d n = normal.normalized();
  const Vector3d q = x - n.dot(x - a) * n;
  const bool inside =
      (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 && (a - c).cross(q - c).dot(n) >= 0;
  return inside ? std::abs(n.dot(x - a)) : edges;
}

// The minimum of a convex function on [0, 1] by ternary search (and its argument).
double MinimiseConvex(const std::function<double(double)>& f, double* argmin = nullptr) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    if (f(m1) < f(m2)) hi = m2;
    else lo = m1;
  }
  const double t = 0.5 * (lo + hi);
  double best = f(t), best_t = t;
  for (double end : {0.0, 1.0}) {
    if (f(end) < best) best = f(end), best_t = end;
  }
  if (argmin) *argmin = best_t;
  return best;
}

// Where a monotone f crosses tau on [lo, hi] (f(lo) and f(hi) on either side), by bisection.
double Crossing(const std::function<double(double)>& f, double lo, double hi, double tau) {
  const bool rising = f(hi) > f(lo);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((f(mid) > tau) == rising) hi = mid;
    else lo = mid;
  }
  return 0.5 * (lo + hi);
}

// Triangles of every kind: random, right-angled, slivers, collinear and coincident corners.
void RandomTriangle(std::mt19937_64* rng, int trial, Vector3d* a, Vector3d* b, Vector3d* c) {
  *a = RandomPoint(rng, 1.0);
  *b = RandomPoint(rng, 1.0);
  *c = RandomPoint(rng, 1.0);
  switch (trial % 10) {
    case 7: *c = *a + 0.37 * (*b - *a); break;                                // collinear
    case 8: *c = *b; break;                                                   // two corners coincide
    case 9: *c = *a + 0.5 * (*b - *a) + 1e-9 * RandomPoint(rng, 1.0); break;  // a sliver
    default: break;
  }
}

TEST(TriangleDistanceTest, PointTriangleMatchesTheProjectionFormula) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 5000; ++trial) {
    Vector3d a, b, c;
    RandomTriangle(&rng, trial, &a, &b, &c);
    const Vector3d x = RandomPoint(&rng, 2.0);
    EXPECT_NEAR(PointTriangleDistance(x, a, b, c), ReferencePointTriangle(x, a, b, c), 1e-12) << trial;
    const Vector3d closest = ClosestPointOnTriangle(x, a, b, c);
    // On the triangle: for a sliver (1e-9 wide) the reference's normal is itself uncertain by ~1e-7, so
    // there the closest point is checked against the edges, which are within 1e-9 of every point on it.
    const double off = trial % 10 == 9
                           ? std::min({PointSegmentDistance(closest, a, b), PointSegmentDistance(closest, b, c),
                                       PointSegmentDistance(closest, c, a)})
                           : ReferencePointTriangle(closest, a, b, c);
    EXPECT_NEAR(off, 0.0, trial % 10 == 9 ? 1e-8 : 1e-12) << "the closest point lies on the triangle " << trial;
  }
  // All three corners at one point.
  EXPECT_DOUBLE_EQ(PointTriangleDistance(Vector3d(3, 4, 0), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()), 5.0);
  // Above the face, beyond an edge, beyond a corner.
  const Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_DOUBLE_EQ(PointTriangleDistance(Vector3d(0.5, 0.5, 3), a, b, c), 3.0);
  EXPECT_DOUBLE_EQ(PointTriangleDistance(Vector3d(1, -4, 3), a, b, c), 5.0);
  EXPECT_DOUBLE_EQ(PointTriangleDistance(Vector3d(-3, -4, 0), a, b, c), 5.0);
}

TEST(TriangleDistanceTest, SegmentSegmentMatchesSearch) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 3000; ++trial) {
    const Vector3d p1 = RandomPoint(&rng, 1.0), q1 = RandomPoint(&rng, 1.0);
    Vector3d p2 = RandomPoint(&rng, 1.0), q2 = RandomPoint(&rng, 1.0);
    if (trial % 10 == 1) q2 = q1 + 0.7 * (p2 - p1);  // parallel
    if (trial % 10 == 2) p2 = p1;                    // a point
    if (trial % 10 == 3) q2 = q1;
    if (trial % 10 == 4) q2 = p1 + 1.4 * (p2 - p1);  // q2 on p's line
    const double searched = MinimiseConvex([&](double s) { return PointSegmentDistance(p1 + s * (p2 - p1), q1, q2); });
    EXPECT_NEAR(SegmentSegmentDistance(p1, p2, q1, q2), searched, 1e-10) << trial;
    EXPECT_NEAR(SegmentSegmentDistance(q1, q2, p1, p2), searched, 1e-10) << trial;
  }
}

TEST(TriangleDistanceTest, SegmentTriangleMatchesSearch) {
  std::mt19937_64 rng(3);
  int crossing = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Vector3d a, b, c;
    RandomTriangle(&rng, trial, &a, &b, &c);
    Vector3d p1 = RandomPoint(&rng, 1.5), p2 = RandomPoint(&rng, 1.5);
    if (trial % 13 == 5) {  // in the triangle's plane
      const Vector3d n = (b - a).cross(c - a).normalized();
      if (n.allFinite()) p1 -= n.dot(p1 - a) * n, p2 -= n.dot(p2 - a) * n;
    }
    if (trial % 13 == 6) p2 = p1;
    const double distance = SegmentTriangleDistance(p1, p2, a, b, c);
    if (trial % 10 == 9) {
      // A sliver 1e-9 wide: its plane is too uncertain for the projection formula, but its distance is
      // within its width below the distance to its edges.
      const double edges = std::min({SegmentSegmentDistance(p1, p2, a, b), SegmentSegmentDistance(p1, p2, b, c),
                                     SegmentSegmentDistance(p1, p2, c, a)});
      EXPECT_LE(distance, edges) << trial;
      EXPECT_GE(distance, edges - 2e-9) << trial;
      continue;
    }
    const double searched =
        MinimiseConvex([&](double t) { return ReferencePointTriangle(p1 + t * (p2 - p1), a, b, c); });
    EXPECT_NEAR(distance, searched, 1e-10) << trial;
    if (searched < 1e-12) ++crossing;
  }
  EXPECT_GT(crossing, 100) << "the random segments cross the triangles often enough";
  // Through the face: 0; parallel above the face at height 0.5: 0.5.
  const Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_DOUBLE_EQ(SegmentTriangleDistance(Vector3d(0.5, 0.5, -1), Vector3d(0.5, 0.5, 1), a, b, c), 0.0);
  EXPECT_DOUBLE_EQ(SegmentTriangleDistance(Vector3d(-5, 0.5, 0.5), Vector3d(5, 0.5, 0.5), a, b, c), 0.5);
}

TEST(TriangleDistanceTest, IntervalWithinTauMatchesBisection) {
  std::mt19937_64 rng(4);
  int checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    Vector3d a, b, c;
    RandomTriangle(&rng, trial, &a, &b, &c);
    const Vector3d p1 = RandomPoint(&rng, 1.5), p2 = RandomPoint(&rng, 1.5);
    const double tau = std::uniform_real_distribution<double>(0.01, 0.8)(rng);
    auto g = [&](double t) { return ReferencePointTriangle(p1 + t * (p2 - p1), a, b, c); };
    double t_min = 0.0;
    const double g_min = MinimiseConvex(g, &t_min);
    double t0 = 0.0, t1 = 0.0;
    const bool any = TriangleParametersWithin(p1, p2, a, b, c, tau, &t0, &t1);
    if (std::abs(g_min - tau) < 1e-3) continue;  // nearly tangent: the crossings are ill-conditioned
    ASSERT_EQ(any, g_min < tau) << trial;
    if (!any) continue;
    const double expected0 = g(0.0) <= tau ? 0.0 : Crossing(g, 0.0, t_min, tau);
    const double expected1 = g(1.0) <= tau ? 1.0 : Crossing(g, t_min, 1.0, tau);
    EXPECT_NEAR(t0, expected0, 1e-8) << trial;
    EXPECT_NEAR(t1, expected1, 1e-8) << trial;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(TriangleDistanceTest, IntervalClosedForms) {
  const Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  double t0, t1;
  // Parallel to the face at height h: wholly within for τ ≥ h over the face, nothing below.
  ASSERT_TRUE(TriangleParametersWithin(Vector3d(0.2, 0.2, 0.3), Vector3d(1.2, 0.2, 0.3), a, b, c, 0.3, &t0, &t1));
  EXPECT_EQ(t0, 0.0);
  EXPECT_EQ(t1, 1.0);
  EXPECT_FALSE(TriangleParametersWithin(Vector3d(0.2, 0.2, 0.3), Vector3d(1.2, 0.2, 0.3), a, b, c, 0.29, &t0, &t1));
  // Through the face along its normal: |t − ½|·L ≤ τ.
  ASSERT_TRUE(TriangleParametersWithin(Vector3d(0.5, 0.5, -1), Vector3d(0.5, 0.5, 1), a, b, c, 0.1, &t0, &t1));
  EXPECT_NEAR(t0, 0.45, 1e-15);
  EXPECT_NEAR(t1, 0.55, 1e-15);
  // In the plane, running out past the edge x = 0 by the length s: the strip beyond an edge is τ wide.
  ASSERT_TRUE(TriangleParametersWithin(Vector3d(1, 0.5, 0), Vector3d(-3, 0.5, 0), a, b, c, 0.25, &t0, &t1));
  EXPECT_EQ(t0, 0.0);
  EXPECT_NEAR(t1, 1.25 / 4.0, 1e-15);
  // A zero-length segment: [0, 0] or nothing.
  ASSERT_TRUE(TriangleParametersWithin(Vector3d(0.5, 0.5, 0.1), Vector3d(0.5, 0.5, 0.1), a, b, c, 0.2, &t0, &t1));
  EXPECT_EQ(t0, 0.0);
  EXPECT_EQ(t1, 0.0);
  EXPECT_FALSE(TriangleParametersWithin(Vector3d(0.5, 0.5, 0.3), Vector3d(0.5, 0.5, 0.3), a, b, c, 0.2, &t0, &t1));
  EXPECT_FALSE(TriangleParametersWithin(Vector3d(0.5, 0.5, 0), Vector3d(1, 0.5, 0), a, b, c, -1.0, &t0, &t1));
}

}  // namespace
}  // namespace plucker
