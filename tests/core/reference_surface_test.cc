#include "plucker/geometry/reference_surface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <random>

#include "plucker/geometry/segment_geometry.h"
#include "plucker/geometry/triangle_distance.h"

namespace plucker {
namespace {

using Eigen::Vector3d;
using Intervals = std::vector<std::pair<double, double>>;

Vector3d RandomPoint(std::mt19937_64* rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return Vector3d(u(*rng), u(*rng), u(*rng));
}

// A random cloud and a random mesh of small triangles (some degenerate), both around the unit cube.
struct Surfaces {
  ReferenceSurface cloud, mesh;
  std::vector<Vector3d> points, vertices;
  std::vector<Eigen::Vector3i> triangles;
};

Surfaces MakeSurfaces(std::mt19937_64* rng) {
  Surfaces s;
  for (int i = 0; i < 3000; ++i) s.points.push_back(RandomPoint(rng, 1.0));
  for (int t = 0; t < 600; ++t) {
    const Vector3d a = RandomPoint(rng, 1.0);
    const Vector3d b = a + RandomPoint(rng, 0.15);
    Vector3d c = a + RandomPoint(rng, 0.15);
    if (t % 20 == 0) c = a + 0.3 * (b - a);  // collinear
    const int base = static_cast<int>(s.vertices.size());
    s.vertices.insert(s.vertices.end(), {a, b, c});
    s.triangles.emplace_back(base, base + 1, t % 25 == 0 ? base : base + 2);  // a repeated corner
  }
  s.cloud = ReferenceSurface::FromPoints(s.points);
  EXPECT_TRUE(ReferenceSurface::FromTriangles(s.vertices, s.triangles, &s.mesh).ok());
  return s;
}

double BruteForcePointDistance(const Surfaces& s, bool mesh, const Vector3d& x) {
  double best = std::numeric_limits<double>::infinity();
  if (!mesh) {
    for (const Vector3d& p : s.points) best = std::min(best, (p - x).norm());
    return best;
  }
  for (const Eigen::Vector3i& t : s.triangles) {
    best = std::min(best, PointTriangleDistance(x, s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]));
  }
  return best;
}

// Every primitive's interval, no tree and no pruning, merged.
Intervals BruteForceIntervals(const Surfaces& s, bool mesh, const Vector3d& p1, const Vector3d& p2, double tau) {
  Intervals all;
  double t0, t1;
  if (!mesh) {
    for (const Vector3d& p : s.points) {
      if (BallParametersWithin(p1, p2, p, tau, &t0, &t1)) all.emplace_back(t0, t1);
    }
  } else {
    for (const Eigen::Vector3i& t : s.triangles) {
      if (TriangleParametersWithin(p1, p2, s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]], tau, &t0, &t1)) {
        all.emplace_back(t0, t1);
      }
    }
  }
  std::sort(all.begin(), all.end());
  Intervals merged;
  for (const auto& i : all) {
    if (!merged.empty() && i.first <= merged.back().second)
      merged.back().second = std::max(merged.back().second, i.second);
    else merged.push_back(i);
  }
  return merged;
}

TEST(ReferenceSurfaceTest, DistancesMatchBruteForce) {
  std::mt19937_64 rng(1);
  const Surfaces s = MakeSurfaces(&rng);
  for (bool mesh : {false, true}) {
    const ReferenceSurface& surface = mesh ? s.mesh : s.cloud;
    EXPECT_EQ(surface.kind(), mesh ? ReferenceSurface::Kind::kTriangles : ReferenceSurface::Kind::kPoints);
    for (int query = 0; query < 300; ++query) {
      const Vector3d x = RandomPoint(&rng, 1.4);
      const double expected = BruteForcePointDistance(s, mesh, x);
      EXPECT_EQ(surface.PointDistance(x), expected);
      EXPECT_TRUE(surface.IsWithin(x, expected));
      EXPECT_FALSE(surface.IsWithin(x, 0.999 * expected));
      // Segments: the least primitive distance, by brute force over the primitives.
      const Vector3d p1 = RandomPoint(&rng, 1.4), p2 = p1 + RandomPoint(&rng, 0.5);
      double segment = std::numeric_limits<double>::infinity();
      if (!mesh) {
        for (const Vector3d& p : s.points) segment = std::min(segment, PointSegmentDistance(p, p1, p2));
      } else {
        for (const Eigen::Vector3i& t : s.triangles) {
          segment =
              std::min(segment, SegmentTriangleDistance(p1, p2, s.vertices[t[0]], s.vertices[t[1]], s.vertices[t[2]]));
        }
      }
      EXPECT_EQ(surface.SegmentDistance(p1, p2), segment);
    }
  }
}

TEST(ReferenceSurfaceTest, IntervalsMatchTheUnionOverEveryPrimitive) {
  std::mt19937_64 rng(2);
  const Surfaces s = MakeSurfaces(&rng);
  int partial = 0;
  for (bool mesh : {false, true}) {
    const ReferenceSurface& surface = mesh ? s.mesh : s.cloud;
    for (int query = 0; query < 400; ++query) {
      const Vector3d p1 = RandomPoint(&rng, 1.3), p2 = RandomPoint(&rng, 1.3);
      // Small τ (stretches here and there) and large (most of the segment, the pruning by covered gaps).
      const double tau = query % 2 == 0 ? std::uniform_real_distribution<double>(0.005, 0.08)(rng)
                                        : std::uniform_real_distribution<double>(0.1, 0.6)(rng);
      // A stretch of no length (the segment touching a ball or a triangle's neighbourhood) may be found or
      // not, as rounding has it: it covers nothing, so both sides leave those out.
      auto drop_points = [](Intervals intervals) {
        intervals.erase(std::remove_if(intervals.begin(), intervals.end(),
                                       [](const auto& i) { return i.second - i.first < 1e-12; }),
                        intervals.end());
        return intervals;
      };
      const Intervals expected = drop_points(BruteForceIntervals(s, mesh, p1, p2, tau));
      const Intervals found = drop_points(surface.ParametersWithin(p1, p2, tau));
      ASSERT_EQ(found.size(), expected.size())
          << query << " mesh " << mesh << " tau " << tau << " found " << ::testing::PrintToString(found) << " expected "
          << ::testing::PrintToString(expected);
      double length = 0.0;
      for (size_t k = 0; k < found.size(); ++k) {
        EXPECT_NEAR(found[k].first, expected[k].first, 1e-12);
        EXPECT_NEAR(found[k].second, expected[k].second, 1e-12);
        if (k > 0) {
          EXPECT_LT(found[k - 1].second, found[k].first) << "sorted and disjoint";
        }
        length += found[k].second - found[k].first;
      }
      EXPECT_NEAR(surface.LengthWithin(p1, p2, tau), length * (p2 - p1).norm(), 1e-12);
      if (found.size() > 1) ++partial;
    }
  }
  EXPECT_GT(partial, 50) << "segments covered in several stretches";
}

TEST(ReferenceSurfaceTest, LengthWithinMatchesDenseSamplingAndSamplesWithinCountsLikeBruteForce) {
  std::mt19937_64 rng(3);
  const Surfaces s = MakeSurfaces(&rng);
  for (bool mesh : {false, true}) {
    const ReferenceSurface& surface = mesh ? s.mesh : s.cloud;
    for (int query = 0; query < 40; ++query) {
      const Vector3d p1 = RandomPoint(&rng, 1.0), p2 = RandomPoint(&rng, 1.0);
      const double tau = 0.04;
      const int n = 2000;
      int inside = 0;
      for (int i = 0; i < n; ++i) {
        const Vector3d x = p1 + (i + 0.5) * (1.0 / n) * (p2 - p1);
        if (BruteForcePointDistance(s, mesh, x) <= tau) ++inside;
      }
      EXPECT_EQ(surface.SamplesWithin(p1, p2, tau, n), inside);
      // Each end of a covered stretch moves the sampled length by at most one spacing.
      const Intervals found = surface.ParametersWithin(p1, p2, tau);
      const double exact = surface.LengthWithin(p1, p2, tau) / (p2 - p1).norm();
      EXPECT_NEAR(static_cast<double>(inside) / n, exact, 2.0 * found.size() / n + 1e-12);
    }
  }
}

TEST(ReferenceSurfaceTest, EdgeCases) {
  const ReferenceSurface empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.PointDistance(Vector3d::Zero()), std::numeric_limits<double>::infinity());
  EXPECT_EQ(empty.SegmentDistance(Vector3d::Zero(), Vector3d::Ones()), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(empty.ParametersWithin(Vector3d::Zero(), Vector3d::Ones(), 1.0).empty());
  EXPECT_EQ(empty.SamplesWithin(Vector3d::Zero(), Vector3d::Ones(), 1.0, 10), 0);

  // One wall, the square [0, 2]² at z = 0, as two triangles.
  ReferenceSurface wall;
  ASSERT_TRUE(
      ReferenceSurface::FromTriangles({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}, {{0, 1, 2}, {0, 2, 3}}, &wall)
          .ok());
  // A segment over the diagonal at height 0.1, running 1 beyond the wall's side x = 2.
  const Vector3d p1(0.5, 1.0, 0.1), p2(3.0, 1.0, 0.1);
  EXPECT_NEAR(wall.LengthWithin(p1, p2, 0.1), 1.5, 1e-15);
  EXPECT_NEAR(wall.LengthWithin(p1, p2, 0.2), 1.5 + std::sqrt(0.2 * 0.2 - 0.1 * 0.1), 1e-15);
  EXPECT_EQ(wall.LengthWithin(p1, p2, 0.09), 0.0);
  EXPECT_TRUE(wall.ParametersWithin(p1, p2, -1.0).empty());
  EXPECT_DOUBLE_EQ(wall.SegmentDistance(p1, p2), 0.1);
  // Zero-length segments.
  ASSERT_EQ(wall.ParametersWithin(p1, p1, 0.1), (Intervals{{0.0, 0.0}}));
  EXPECT_TRUE(wall.ParametersWithin(p1, p1, 0.05).empty());
  EXPECT_EQ(wall.LengthWithin(p1, p1, 0.1), 0.0);

  ReferenceSurface bad;
  const Status status =
      ReferenceSurface::FromTriangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 3, 1}}, &bad);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.message(), "triangle 1: corner 3 is not a vertex (there are 3)");
  EXPECT_FALSE(ReferenceSurface::FromTriangles({{0, 0, 0}}, {{0, -1, 0}}, &bad).ok());
}

}  // namespace
}  // namespace plucker
