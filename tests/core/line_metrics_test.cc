#include "plucker/metrics/line_metrics.h"

#include "plucker/triangulation/plucker_correction.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace plucker {
namespace {

// The 12 edges of the unit cube centred at the origin, numbered as in Wu et al. (2015), Fig. 3: the
// paper's pair lists (below) fix the numbering up to symmetry; we recover it by classifying pairs.
std::vector<PluckerLine> CubeEdges() {
  std::vector<PluckerLine> edges;
  const double h = 0.5;
  for (int axis = 0; axis < 3; ++axis) {
    for (double a : {-h, h}) {
      for (double b : {-h, h}) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d(axis) = 1.0;
        p((axis + 1) % 3) = a;
        p((axis + 2) % 3) = b;
        edges.push_back(PluckerLine::FromPointDirection(p, d).Normalized());
      }
    }
  }
  return edges;
}

// Relationship classes of Table 4, from the geometry: P-I parallel edges of one face, P-II parallel
// diagonal-opposite edges, O-I orthogonal edges that meet, O-II orthogonal skew edges.
enum Relation { kPI, kPII, kOI, kOII };

Relation Classify(const PluckerLine& a, const PluckerLine& b) {
  const bool parallel = std::abs(a.UnitDirection().dot(b.UnitDirection())) > 0.5;
  const double distance = LineDistance(a, b);
  if (parallel) return distance < 1.2 ? kPI : kPII;
  return distance < 1e-9 ? kOI : kOII;
}

TEST(LineMetricsTest, Table4CubeEdges) {
  const std::vector<PluckerLine> edges = CubeEdges();
  // Expected (d_E, d_O, d_QR) per class, two decimals as printed in Table 4.
  const double expected[4][3] = {{0.82, 1.57, 0.84}, {1.15, 3.14, 1.23}, {1.29, 1.57, 1.40}, {1.29, 2.09, 1.55}};
  int counts[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < edges.size(); ++i) {
    for (size_t j = i + 1; j < edges.size(); ++j) {
      const Relation r = Classify(edges[i], edges[j]);
      ++counts[r];
      EXPECT_NEAR(EuclideanLineDistance(edges[i], edges[j]), expected[r][0], 0.005) << i << "," << j;
      EXPECT_NEAR(OrthogonalLineDistance(edges[i], edges[j]), expected[r][1], 0.005) << i << "," << j;
      EXPECT_NEAR(QuasiRiemannianLineDistance(edges[i], edges[j]), expected[r][2], 0.005) << i << "," << j;
    }
  }
  // The paper's lists: 12 P-I, 6 P-II, 24 O-I, 24 O-II pairs.
  EXPECT_EQ(counts[kPI], 12);
  EXPECT_EQ(counts[kPII], 6);
  EXPECT_EQ(counts[kOI], 24);
  EXPECT_EQ(counts[kOII], 24);
}

using testing::RandomLine;

TEST(LineMetricsTest, ZeroSymmetricSignInvariant) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 2000; ++trial) {
    const PluckerLine a = RandomLine(&rng, 3.0);
    const PluckerLine b = RandomLine(&rng, 3.0);
    const PluckerLine minus_b(-2.5 * b.coords());  // another representative of b
    for (auto metric : {&EuclideanLineDistance, &OrthogonalLineDistance, &QuasiRiemannianLineDistance}) {
      EXPECT_NEAR(metric(a, a), 0.0, 1e-12);
      EXPECT_NEAR(metric(a, PluckerLine(-a.coords())), 0.0, 1e-12);
      EXPECT_NEAR(metric(a, b), metric(b, a), 1e-12);
      EXPECT_NEAR(metric(a, b), metric(a, minus_b), 1e-12);
      EXPECT_GT(metric(a, b), 0.0);
    }
  }
}

// Independent evaluation of Eq. (97a): the length on S⁵ of the Klein projection X*(t) of the chord
// (1 − t)X0 + tX1 (Eq. 96), as a fine polyline with Richardson extrapolation.
double PolylineLength(const Vector6d& x0, const Vector6d& x1, int n) {
  double length = 0.0;
  Vector6d previous = LinaCorrection(x0);
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const Vector6d current = LinaCorrection((1.0 - t) * x0 + t * x1);
    length += (current - previous).norm();
    previous = current;
  }
  return length;
}

TEST(LineMetricsTest, QuadratureMatchesTheArcLengthOfTheProjectedChord) {
  std::mt19937_64 rng(2);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const PluckerLine a = RandomLine(&rng, 2.0);
    const PluckerLine b = RandomLine(&rng, 2.0);
    // Take the sign that the metric's minimum picks (the shorter chord), then compare that chord.
    const Vector6d x0 = a.coords();
    const Vector6d x1 = b.coords();
    const double d = QuasiRiemannianLineDistance(a, b);
    const double l_plus = 2.0 * PolylineLength(x0, x1, 1 << 18) - PolylineLength(x0, x1, 1 << 17);
    const double l_minus = 2.0 * PolylineLength(x0, -x1, 1 << 18) - PolylineLength(x0, -x1, 1 << 17);
    const double reference = std::min(l_plus, l_minus);
    worst = std::max(worst, std::abs(d - reference));
    EXPECT_NEAR(d, reference, 1e-9);
  }
  std::cout << "worst |quadrature - polyline| = " << worst << "\n";
}

TEST(LineMetricsTest, CoplanarClosedFormAgreesWithQuadrature) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    // Two lines through a common point are coplanar: Eq. (80) applies exactly.
    const Eigen::Vector3d p = 2.0 * testing::RandomUnit(&rng);
    const PluckerLine a = PluckerLine::FromPointDirection(p, testing::RandomUnit(&rng)).Normalized();
    const PluckerLine b = PluckerLine::FromPointDirection(p, testing::RandomUnit(&rng)).Normalized();
    const double dot = std::abs(a.coords().dot(b.coords()));
    // Perturb b off the plane by 1e-9 so that the quadrature path runs, then compare.
    const PluckerLine b_off =
        PluckerLine::FromPointDirection(p + 1e-9 * testing::RandomUnit(&rng), b.direction()).Normalized();
    EXPECT_NEAR(QuasiRiemannianLineDistance(a, b), std::acos(dot), 1e-7);
    EXPECT_NEAR(QuasiRiemannianLineDistance(a, b_off), QuasiRiemannianLineDistance(a, b), 1e-7);
  }
}

TEST(LineMetricsTest, OrthogonalSpecialCasesOfEq75) {
  // Lines through the origin: d_o = 2·angle (Eq. 78). Lines at infinity: 2·angle between the planes.
  const double theta = 0.3;
  const PluckerLine a = PluckerLine::FromPointDirection(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0));
  const PluckerLine b =
      PluckerLine::FromPointDirection(Eigen::Vector3d::Zero(), Eigen::Vector3d(std::cos(theta), std::sin(theta), 0));
  EXPECT_NEAR(OrthogonalLineDistance(a, b), 2.0 * theta, 1e-12);
  Vector6d inf_a, inf_b;
  inf_a << 0, 0, 1, 0, 0, 0;
  inf_b << 0, std::sin(theta), std::cos(theta), 0, 0, 0;
  EXPECT_NEAR(OrthogonalLineDistance(PluckerLine(inf_a), PluckerLine(inf_b)), 2.0 * theta, 1e-12);
  // A finite line against itself and nearby: small and continuous.
  const PluckerLine c = PluckerLine::FromPointDirection(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0));
  const PluckerLine c2 = PluckerLine::FromPointDirection(Eigen::Vector3d(0, 1 + 1e-6, 0), Eigen::Vector3d(1, 0, 0));
  EXPECT_LT(OrthogonalLineDistance(c, c2), 1e-5);
}

TEST(LineMetricsTest, NearbyLinesKeepFullPrecision) {
  // Distances far below √ε: a rotation of 1e-11 rad about a point on the line.
  const PluckerLine a =
      PluckerLine::FromPointDirection(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0)).Normalized();
  const double eps = 1e-11;
  const PluckerLine b =
      PluckerLine::FromPointDirection(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(std::cos(eps), 0, std::sin(eps)))
          .Normalized();
  const double euclid = EuclideanLineDistance(a, b);
  EXPECT_GT(euclid, 0.0);
  EXPECT_NEAR(QuasiRiemannianLineDistance(a, b) / euclid, 1.0, 1e-3);
}

// An independent high-precision d_QR: the length of the Klein projection of the chord (Eq. 96–97a) as a
// fine polyline in __float128 (113-bit mantissa), with Richardson extrapolation, on the branch of the
// sign that makes X0ᵀX1 ≥ 0 (the other branch is at least π/2 long for nearby lines).
using Quad = __float128;

Quad QuadSqrt(Quad x) {
  if (x <= 0) return 0;
  Quad r = std::sqrt(static_cast<double>(x));
  for (int i = 0; i < 3; ++i) r = 0.5 * (r + x / r);  // Newton: doubles the digits each step
  return r;
}

using Quad6 = std::array<Quad, 6>;

Quad Norm(const Quad* v, int n) {
  Quad sum = 0;
  for (int i = 0; i < n; ++i) sum += v[i] * v[i];
  return QuadSqrt(sum);
}

// Eq. (18a) in quad precision: the nearest unit Klein point.
Quad6 QuadKleinProjection(const Quad6& l) {
  const Quad n = Norm(l.data(), 6);
  Quad a[3], b[3];
  for (int i = 0; i < 3; ++i) a[i] = (l[i] + l[i + 3]) / n, b[i] = (l[i] - l[i + 3]) / n;
  const Quad na = Norm(a, 3);
  const Quad nb = Norm(b, 3);
  Quad6 out;
  for (int i = 0; i < 3; ++i) {
    out[i] = 0.5 * (a[i] / na + b[i] / nb);
    out[i + 3] = 0.5 * (a[i] / na - b[i] / nb);
  }
  return out;
}

Quad QuadPolyline(const Quad6& x0, const Quad6& x1, int n) {
  Quad length = 0;
  Quad6 previous = QuadKleinProjection(x0);
  for (int k = 1; k <= n; ++k) {
    const Quad t = static_cast<Quad>(k) / n;
    Quad6 point;
    for (int i = 0; i < 6; ++i) point[i] = (1 - t) * x0[i] + t * x1[i];
    const Quad6 current = QuadKleinProjection(point);
    Quad step[6];
    for (int i = 0; i < 6; ++i) step[i] = current[i] - previous[i];
    length += Norm(step, 6);
    previous = current;
  }
  return length;
}

double HighPrecisionQr(const PluckerLine& a, const PluckerLine& b) {
  Quad6 x0, x1;
  for (int i = 0; i < 6; ++i) x0[i] = a.coords()(i), x1[i] = b.coords()(i);
  const Quad6 k0 = QuadKleinProjection(x0);
  Quad6 k1 = QuadKleinProjection(x1);
  Quad dot = 0;
  for (int i = 0; i < 6; ++i) dot += k0[i] * k1[i];
  if (dot < 0) {
    for (Quad& v : k1) v = -v;
  }
  return static_cast<double>(2 * QuadPolyline(k0, k1, 512) - QuadPolyline(k0, k1, 256));
}

TEST(LineMetricsTest, NearbyLinesAgreeWithAHighPrecisionComputation) {
  // Distinct lines closer than d_E ≈ 2e-8, where q± of the opposite sign round to exactly 2: rigid
  // motions of 1e-10 … 1e-6 rad about random axes through random points.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-10.0, -6.0);
  int zeros = 0;
  double worst = 0.0;
  for (int pair = 0; pair < 40; ++pair) {
    const PluckerLine a = RandomLine(&rng, 2.0);
    const double angle = std::pow(10.0, exponent(rng));
    const Eigen::Vector3d pivot = 2.0 * testing::RandomUnit(&rng);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, testing::RandomUnit(&rng)).toRotationMatrix();
    const Eigen::Vector3d p = R * (a.PointClosestToOrigin() - pivot) + pivot;
    const PluckerLine b = PluckerLine::FromPointDirection(p, R * a.UnitDirection()).Normalized();
    const double d_qr = QuasiRiemannianLineDistance(a, b);
    const double reference = HighPrecisionQr(a, b);
    zeros += d_qr == 0.0;
    ASSERT_GT(reference, 0.0) << pair;
    worst = std::max(worst, std::abs(d_qr - reference));
    // Relative 1e-6, or 1e-16 absolute: the inputs' own rounding (1e-16 of |L| = 1) bounds what any
    // double computation can resolve.
    EXPECT_NEAR(d_qr, reference, 1e-6 * reference + 1e-16)
        << "pair " << pair << ": rotation " << angle << " rad, d_QR " << d_qr << ", reference " << reference;
  }
  std::cout << "nearby lines: " << zeros << " of 40 d_QR exactly 0; worst absolute error " << worst << "\n";
  EXPECT_EQ(zeros, 0);
}

TEST(LineMetricsTest, DocumentsWhetherTheTriangleInequalityFailsForQuasiRiemannian) {
  // d_QR is a length of one particular curve, not an infimum over curves, so nothing guarantees the
  // triangle inequality. Search random triples; the outcome is printed and pinned here: it does fail, rarely.
  std::mt19937_64 rng(4);
  int violations = 0;
  double worst = 0.0;
  const int triples = 200000;
  for (int trial = 0; trial < triples; ++trial) {
    const double radius = (trial % 2 == 0) ? 0.5 : 3.0;
    const PluckerLine a = RandomLine(&rng, radius);
    const PluckerLine b = RandomLine(&rng, radius);
    const PluckerLine c = RandomLine(&rng, radius);
    const double excess =
        QuasiRiemannianLineDistance(a, c) - (QuasiRiemannianLineDistance(a, b) + QuasiRiemannianLineDistance(b, c));
    if (excess > 1e-12) {
      ++violations;
      worst = std::max(worst, excess);
    }
  }
  // Measured when written: 10 violations in 200,000 triples, worst excess 0.018 rad. It can fail.
  std::cout << "d_QR triangle inequality: " << violations << " violations in " << triples
            << " random triples, worst excess " << worst << " rad\n";
  RecordProperty("triangle_violations", violations);
  EXPECT_GT(violations, 0);
}

}  // namespace
}  // namespace plucker
