#include "plucker/evaluation/segment_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "plucker/geometry/segment_geometry.h"

namespace plucker::evaluation {
namespace {

using Eigen::Vector3d;

// Distance between two segments by ternary search over a's parameter (the distance from a moving
// point to a convex set is convex), independent of the index and of the capsule code. 90 steps shrink
// the interval by (2/3)^90 ~ 1e-16, to the last bit of the parameter.
double SegmentDistance(const SegmentIndex::Segment& a, const SegmentIndex::Segment& b) {
  double lo = 0.0, hi = 1.0;
  auto f = [&](double t) { return PointSegmentDistance(a.p1 + t * (a.p2 - a.p1), b.p1, b.p2); };
  for (int i = 0; i < 90; ++i) {
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    if (f(m1) < f(m2)) hi = m2;
    else lo = m1;
  }
  return f(0.5 * (lo + hi));
}

std::vector<SegmentIndex::Segment> RandomSegments(std::mt19937_64* rng, int n, double spread, double max_length) {
  std::uniform_real_distribution<double> u(-spread, spread), len(0.0, max_length);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<SegmentIndex::Segment> segments;
  for (int i = 0; i < n; ++i) {
    const Vector3d p(u(*rng), u(*rng), u(*rng));
    const Vector3d d = Vector3d(g(*rng), g(*rng), g(*rng)).normalized();
    segments.push_back({p, p + len(*rng) * d});
  }
  return segments;
}

TEST(SegmentIndexTest, CandidatesIncludeEverySegmentWithinTheRadius) {
  std::mt19937_64 rng(3);
  for (double cell : {0.05, 0.3, 2.0}) {
    const auto segments = RandomSegments(&rng, 400, 2.0, 1.5);
    const SegmentIndex index(segments, cell);
    SegmentIndex::Query query(index);
    const auto queries = RandomSegments(&rng, 100, 2.5, 1.5);
    size_t total_candidates = 0, total_within = 0;
    for (const auto& q : queries) {
      std::vector<double> distance(segments.size());  // once per query, for every radius
      for (size_t i = 0; i < segments.size(); ++i) distance[i] = SegmentDistance(q, segments[i]);
      for (double radius : {0.0, 0.05, 0.2}) {
        const std::vector<int> candidates = index.Candidates(q.p1, q.p2, radius);
        EXPECT_TRUE(std::is_sorted(candidates.begin(), candidates.end()));
        EXPECT_EQ(std::adjacent_find(candidates.begin(), candidates.end()), candidates.end());
        std::vector<int> reused = query.Candidates(q.p1, q.p2, radius);  // the allocation-free form
        std::sort(reused.begin(), reused.end());
        EXPECT_EQ(reused, candidates);
        for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
          if (distance[i] > radius) continue;
          ++total_within;
          EXPECT_TRUE(std::binary_search(candidates.begin(), candidates.end(), i))
              << "segment " << i << " within " << radius << " was not a candidate (cell " << cell << ")";
        }
        total_candidates += candidates.size();
      }
    }
    // And it prunes: far fewer candidates than all pairs.
    EXPECT_LT(total_candidates, queries.size() * 3 * segments.size() / 2) << cell;
    EXPECT_GT(total_within, 0u);
  }
}

TEST(SegmentIndexTest, QueriesFarOutsideFindNothing) {
  std::mt19937_64 rng(4);
  const SegmentIndex index(RandomSegments(&rng, 50, 1.0, 0.5), 0.2);
  EXPECT_TRUE(index.Candidates(Vector3d(100, 0, 0), Vector3d(101, 0, 0), 1.0).empty());
  EXPECT_FALSE(index.Candidates(Vector3d(-100, 0, 0), Vector3d(100, 0, 0), 3.0).empty());
}

TEST(SegmentIndexTest, EmptyAndDegenerateInputs) {
  const SegmentIndex empty({}, 1.0);
  EXPECT_TRUE(empty.Candidates(Vector3d::Zero(), Vector3d::Ones(), 1.0).empty());
  // All segments at one point, a bad cell size: still answers.
  const SegmentIndex point({{Vector3d::Ones(), Vector3d::Ones()}, {Vector3d::Ones(), Vector3d::Ones()}}, -1.0);
  EXPECT_EQ(point.Candidates(Vector3d::Ones(), Vector3d::Ones(), 0.0).size(), 2u);
  // A huge extent with a tiny cell: the grid is coarsened instead of overflowing its keys.
  const SegmentIndex wide({{Vector3d(-1e9, 0, 0), Vector3d(-1e9, 0, 0)}, {Vector3d(1e9, 0, 0), Vector3d(1e9, 0, 0)}},
                          1e-6);
  EXPECT_EQ(wide.Candidates(Vector3d(1e9, 0, 0), Vector3d(1e9, 0, 0), 1.0), std::vector<int>{1});
  EXPECT_TRUE(empty.Candidates(Vector3d(NAN, 0, 0), Vector3d::Ones(), 1.0).empty());
}

}  // namespace
}  // namespace plucker::evaluation
