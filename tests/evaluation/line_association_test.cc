#include "plucker/evaluation/line_association.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include "support/evaluation_helpers.h"

namespace plucker::evaluation {
namespace {

using Eigen::Vector3d;

using testing::MapSegment;

LineAssociationOptions Options(double max_distance, double max_angle_deg = 15.0) {
  LineAssociationOptions options;
  options.max_distance = max_distance;
  options.max_angle_deg = max_angle_deg;
  return options;
}

TEST(LineAssociationTest, GateChecksAngleDistanceAndOverlap) {
  const MapLine r = MapSegment(Vector3d(0, 0, 0), Vector3d(2, 0, 0));
  LinePair pair;
  // Parallel at 0.05: passes a 0.1 gate, not a 0.04 one; overlap is the shared share of r.
  EXPECT_TRUE(AllowedLinePair(r, MapSegment(Vector3d(0.5, 0.05, 0), Vector3d(3, 0.05, 0)), Options(0.1), &pair));
  EXPECT_NEAR(pair.distance, 0.05, 1e-15);
  EXPECT_NEAR(pair.overlap, 0.75, 1e-15);
  EXPECT_NEAR(pair.angle_deg, 0.0, 1e-12);
  EXPECT_FALSE(AllowedLinePair(r, MapSegment(Vector3d(0.5, 0.05, 0), Vector3d(3, 0.05, 0)), Options(0.04), &pair));
  // Collinear but disjoint: no overlap.
  EXPECT_FALSE(AllowedLinePair(r, MapSegment(Vector3d(2.1, 0, 0), Vector3d(3, 0, 0)), Options(1.0), &pair));
  // 20° apart: out of a 15° gate, inside a 25° one.
  const Vector3d d(std::cos(20 * M_PI / 180), std::sin(20 * M_PI / 180), 0);
  EXPECT_FALSE(
      AllowedLinePair(r, MapSegment(Vector3d(1, 0, 0) - 0.1 * d, Vector3d(1, 0, 0) + 0.1 * d), Options(1.0), &pair));
  EXPECT_TRUE(AllowedLinePair(r, MapSegment(Vector3d(1, 0, 0) - 0.1 * d, Vector3d(1, 0, 0) + 0.1 * d), Options(1.0, 25),
                              &pair));
  EXPECT_NEAR(pair.angle_deg, 20.0, 1e-9);
  // The distance is measured where e lies over r: a segment that rises to 1.0 beyond r's end but is at
  // most 0.02 off over r passes a 0.03 gate (the slope is 0.1 per unit along x).
  EXPECT_TRUE(AllowedLinePair(r, MapSegment(Vector3d(1.8, 0.0, 0), Vector3d(11.8, 1.0, 0)), Options(0.03), &pair));
  EXPECT_NEAR(pair.distance, 0.02, 1e-12);
}

// All pairs the gate allows, by brute force.
size_t AllowedByBruteForce(const std::vector<MapLine>& reference, const std::vector<MapLine>& estimate,
                           const LineAssociationOptions& options) {
  size_t n = 0;
  LinePair pair;
  for (const MapLine& r : reference) {
    for (const MapLine& e : estimate) n += AllowedLinePair(r, e, options, &pair) ? 1 : 0;
  }
  return n;
}

struct Maps {
  std::vector<MapLine> reference, estimate;
  std::vector<int> truth;  // truth[j] = reference index of estimate j, −1 for an outlier
};

// Reference segments in a box; the estimate is a shuffled, noisy copy of most of them plus outliers.
Maps MakeMaps(std::mt19937_64* rng, int n, int outliers, double noise) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.1, 0.4);
  std::normal_distribution<double> g(0.0, 1.0);
  Maps maps;
  for (int i = 0; i < n; ++i) {
    const Vector3d a(u(*rng), u(*rng), u(*rng));
    maps.reference.push_back(MapSegment(a, a + len(*rng) * Vector3d(g(*rng), g(*rng), g(*rng)).normalized()));
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), *rng);
  for (int i : order) {
    if (i % 10 == 9) continue;  // missed by the estimate
    const MapLine& r = maps.reference[i];
    const Vector3d a = r.p1 + noise * Vector3d(g(*rng), g(*rng), g(*rng));
    const Vector3d b = r.p2 + noise * Vector3d(g(*rng), g(*rng), g(*rng));
    maps.estimate.push_back(MapSegment(a, b));
    maps.truth.push_back(i);
  }
  for (int k = 0; k < outliers; ++k) {
    const Vector3d a(u(*rng), u(*rng), u(*rng));
    maps.estimate.push_back(MapSegment(a, a + len(*rng) * Vector3d(g(*rng), g(*rng), g(*rng)).normalized()));
    maps.truth.push_back(-1);
  }
  return maps;
}

TEST(LineAssociationTest, IndexFindsEveryAllowedPair) {
  std::mt19937_64 rng(7);
  for (double max_distance : {0.01, 0.05, 0.3}) {
    const Maps maps = MakeMaps(&rng, 300, 100, 0.005);
    LineAssociation association;
    std::string error;
    ASSERT_TRUE(AssociateLines(maps.reference, maps.estimate, Options(max_distance), &association, &error)) << error;
    EXPECT_EQ(association.allowed_pairs, AllowedByBruteForce(maps.reference, maps.estimate, Options(max_distance)));
    EXPECT_GT(association.allowed_pairs, 0u);
  }
}

TEST(LineAssociationTest, RecoversTheShuffledCorrespondenceAndLeavesOutliersOut) {
  std::mt19937_64 rng(8);
  const Maps maps = MakeMaps(&rng, 200, 40, 0.002);
  LineAssociation association;
  std::string error;
  ASSERT_TRUE(AssociateLines(maps.reference, maps.estimate, Options(0.02, 10.0), &association, &error)) << error;
  int correct = 0;
  for (const LinePair& pair : association.pairs) correct += maps.truth[pair.estimate] == pair.reference ? 1 : 0;
  const int expected_pairs =
      static_cast<int>(std::count_if(maps.truth.begin(), maps.truth.end(), [](int t) { return t >= 0; }));
  EXPECT_EQ(correct, expected_pairs);
  EXPECT_EQ(static_cast<int>(association.pairs.size()), expected_pairs);
  for (int j : association.unmatched_estimate) EXPECT_EQ(maps.truth[j], -1) << j;
  EXPECT_EQ(association.unmatched_estimate.size(), 40u);
  EXPECT_EQ(association.unmatched_reference.size(), 200u - expected_pairs);
  // Every index appears exactly once across pairs and unmatched lists.
  std::vector<int> seen(maps.estimate.size(), 0);
  for (const LinePair& p : association.pairs) ++seen[p.estimate];
  for (int j : association.unmatched_estimate) ++seen[j];
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
}

TEST(LineAssociationTest, PrefersTheCloserOfTwoCandidatesForOneReferenceLine) {
  const std::vector<MapLine> reference = {MapSegment(Vector3d(0, 0, 0), Vector3d(1, 0, 0))};
  const std::vector<MapLine> estimate = {MapSegment(Vector3d(0, 0.03, 0), Vector3d(1, 0.03, 0)),
                                         MapSegment(Vector3d(0, 0.01, 0), Vector3d(1, 0.01, 0))};
  LineAssociation association;
  std::string error;
  ASSERT_TRUE(AssociateLines(reference, estimate, Options(0.1), &association, &error));
  ASSERT_EQ(association.pairs.size(), 1u);
  EXPECT_EQ(association.pairs[0].estimate, 1);
  EXPECT_EQ(association.unmatched_estimate, std::vector<int>{0});
}

TEST(LineAssociationTest, SameAssociationAfterASimilarityWithTheMatchingCostFrame) {
  std::mt19937_64 rng(9);
  const Maps maps = MakeMaps(&rng, 150, 30, 0.01);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.8, Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const double s = 37.0;
  const Vector3d t(1000.0, -250.0, 40.0);
  auto move = [&](std::vector<MapLine> lines) {
    for (MapLine& l : lines) l = MapSegment(s * R * l.p1 + t, s * R * l.p2 + t);
    return lines;
  };
  LineAssociation here, moved;
  std::string error;
  ASSERT_TRUE(AssociateLines(maps.reference, maps.estimate, Options(0.05), &here, &error));
  // In the moved world the cost frame undoes the move's scale and translation (d_QR is rotation invariant).
  LineAssociationOptions options = Options(0.05 * s);
  options.cost_scale = 1.0 / s;
  options.cost_shift = -t / s;
  ASSERT_TRUE(AssociateLines(move(maps.reference), move(maps.estimate), options, &moved, &error));
  ASSERT_EQ(here.pairs.size(), moved.pairs.size());
  for (size_t k = 0; k < here.pairs.size(); ++k) {
    EXPECT_EQ(here.pairs[k].reference, moved.pairs[k].reference);
    EXPECT_EQ(here.pairs[k].estimate, moved.pairs[k].estimate);
    EXPECT_NEAR(here.pairs[k].cost, moved.pairs[k].cost, 1e-9);
  }
}

TEST(LineAssociationTest, RefusesBadOptionsAndNonFiniteLines) {
  const std::vector<MapLine> one = {MapSegment(Vector3d::Zero(), Vector3d::UnitX())};
  LineAssociation a;
  std::string error;
  EXPECT_FALSE(AssociateLines(one, one, Options(0.0), &a, &error));
  EXPECT_FALSE(AssociateLines(one, one, Options(NAN), &a, &error));
  EXPECT_FALSE(AssociateLines(one, one, Options(0.1, 0.0), &a, &error));
  EXPECT_FALSE(AssociateLines(one, one, Options(0.1, 91.0), &a, &error));
  std::vector<MapLine> bad = {one[0], one[0]};
  bad[1].p1.y() = INFINITY;
  EXPECT_FALSE(AssociateLines(one, bad, Options(0.1), &a, &error));
  EXPECT_EQ(error, "estimated line 1 has non-finite coordinates");
  ASSERT_TRUE(AssociateLines(one, {}, Options(0.1), &a, &error));
  EXPECT_EQ(a.unmatched_reference, std::vector<int>{0});
}

}  // namespace
}  // namespace plucker::evaluation
