#include "plucker/metrics/line_metrics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace plucker {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

}  // namespace
}  // namespace plucker
