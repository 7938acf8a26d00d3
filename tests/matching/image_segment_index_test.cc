#include "plucker/matching/image_segment_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace plucker::matching {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Brute force: the key of every segment against the query, with the angle difference taken modulo π and
// the offset compared after flipping its sign when the angles are nearer across the wrap.
std::set<int> BruteForce(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& segments,
                         const Eigen::Vector2d& center, double theta, double rho, double angle_tol, double rho_tol) {
  std::set<int> found;
  for (size_t k = 0; k < segments.size(); ++k) {
    double t, r;
    ImageSegmentIndex::LineKey(segments[k].first, segments[k].second, center, &t, &r);
    const double direct = std::abs(t - theta);
    const double across = kPi - direct;
    const bool wraps = across < direct;
    if (std::min(direct, across) > angle_tol) continue;
    if (std::abs((wraps ? -r : r) - rho) > rho_tol) continue;
    found.insert(static_cast<int>(k));
  }
  return found;
}

TEST(ImageSegmentIndexTest, LineKeyIsTheDirectionAngleAndSignedOffset) {
  const Eigen::Vector2d center(100.0, 50.0);
  double theta, rho;
  // A horizontal line 10 px below the centre: θ = 0, normal (0, 1), ρ = +10; either endpoint order.
  ImageSegmentIndex::LineKey({0.0, 60.0}, {30.0, 60.0}, center, &theta, &rho);
  EXPECT_NEAR(theta, 0.0, 1e-15);
  EXPECT_NEAR(rho, 10.0, 1e-12);
  ImageSegmentIndex::LineKey({30.0, 60.0}, {0.0, 60.0}, center, &theta, &rho);
  EXPECT_NEAR(theta, 0.0, 1e-15);
  EXPECT_NEAR(rho, 10.0, 1e-12);
  // A vertical line 20 px left of the centre: θ = π/2, normal (−1, 0), ρ = +20.
  ImageSegmentIndex::LineKey({80.0, 0.0}, {80.0, 9.0}, center, &theta, &rho);
  EXPECT_NEAR(theta, kPi / 2, 1e-15);
  EXPECT_NEAR(rho, 20.0, 1e-12);
}

TEST(ImageSegmentIndexTest, QueryFindsExactlyWhatBruteForceFinds) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(0.0, 640.0), y(0.0, 480.0);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
  for (int k = 0; k < 400; ++k) segments.push_back({{x(rng), y(rng)}, {x(rng), y(rng)}});
  // Near-horizontal segments on both sides of the wrap, the case where offsets change sign.
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d p(x(rng), y(rng));
    const double a = (k % 2 ? 1.0 : -1.0) * 0.02 * (k % 7);
    segments.push_back({p, p + 50.0 * Eigen::Vector2d(std::cos(a), std::sin(a))});
  }
  const Eigen::Vector2d center(320.0, 240.0);
  const ImageSegmentIndex index(segments, center, 2.0 * kPi / 180.0);
  std::uniform_real_distribution<double> angle(0.0, kPi), offset(-300.0, 300.0);
  int nonempty = 0;
  for (int q = 0; q < 2000; ++q) {
    const double theta = q < 500 ? (q % 2 ? 0.001 * (q % 20) : kPi - 0.001 * (q % 20)) : angle(rng);
    const double rho = q < 500 ? y(rng) - 240.0 : offset(rng);
    const double angle_tol = (1.0 + q % 5) * kPi / 180.0;
    const double rho_tol = 2.0 + q % 30;
    std::set<int> found;
    index.Query(theta, rho, angle_tol, rho_tol, [&](int s) { EXPECT_TRUE(found.insert(s).second) << "visited twice"; });
    EXPECT_EQ(found, BruteForce(segments, center, theta, rho, angle_tol, rho_tol)) << "query " << q;
    nonempty += !found.empty();
  }
  EXPECT_GT(nonempty, 300);  // the comparison is not vacuous
}

// Tolerances wider than π/2 (which reaches every angle), as options from a script or a corrupt cluster
// task may ask (found by map_lines_task_fuzzer: a bin index beyond the index's arrays): the segments
// brute force finds, each once; a query that is not a number finds nothing.
TEST(ImageSegmentIndexTest, ToleranceBeyondAQuarterTurnAndNonFiniteQueries) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(0.0, 640.0), y(0.0, 480.0);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments;
  for (int k = 0; k < 200; ++k) segments.push_back({{x(rng), y(rng)}, {x(rng), y(rng)}});
  const Eigen::Vector2d center(320.0, 240.0);
  const ImageSegmentIndex index(segments, center, 2.0 * kPi / 180.0);
  for (double angle_tol : {kPi / 2.0, 3.0, 1e6, 1e300, std::numeric_limits<double>::infinity()}) {
    for (double theta : {0.0, 0.4, kPi - 1e-9}) {
      std::set<int> found;
      index.Query(theta, 30.0, angle_tol, 80.0, [&](int s) { EXPECT_TRUE(found.insert(s).second) << "visited twice"; });
      EXPECT_EQ(found, BruteForce(segments, center, theta, 30.0, angle_tol, 80.0)) << angle_tol << " " << theta;
      EXPECT_FALSE(found.empty());
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int visits = 0;
  index.Query(nan, 0.0, 0.1, 10.0, [&](int) { ++visits; });
  index.Query(0.5, nan, 0.1, 10.0, [&](int) { ++visits; });
  index.Query(0.5, 0.0, nan, 10.0, [&](int) { ++visits; });
  index.Query(std::numeric_limits<double>::infinity(), 0.0, 0.1, 10.0, [&](int) { ++visits; });
  EXPECT_EQ(visits, 0);
}

TEST(ImageSegmentIndexTest, EmptyIndexFindsNothing) {
  const ImageSegmentIndex index({}, {0.0, 0.0}, 0.1);
  int visits = 0;
  index.Query(1.0, 0.0, 3.0, 1e9, [&](int) { ++visits; });
  EXPECT_EQ(visits, 0);
}

}  // namespace
}  // namespace plucker::matching
