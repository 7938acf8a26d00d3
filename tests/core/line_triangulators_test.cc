#include "plucker/triangulation/line_triangulators.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "plucker/metrics/line_metrics.h"
#include "plucker/triangulation/line_opta.h"
#include "support/test_scenes.h"

namespace plucker {
namespace {

TEST(LineTriangulatorsTest, RegistryKnowsEveryMethodAndRejectsUnknownNames) {
  for (const char* name : {"lin", "lina", "opta", "opta-enum"}) {
    EXPECT_NE(FindLineTriangulator(name), nullptr) << name;
  }
  EXPECT_EQ(FindLineTriangulator("optb"), nullptr);
  EXPECT_EQ(LineTriangulatorNames().size(), 4u);
}

TEST(LineTriangulatorsTest, NoiseFreeDataGivesTheTrueLineForTwoToTwelveViews) {
  std::mt19937_64 rng(42);
  for (int views = 2; views <= 12; ++views) {
    for (int trial = 0; trial < 20; ++trial) {
      const testing::RandomTrack track = testing::MakeRandomTrack(&rng, views, 0.0, 2);
      for (const std::string& name : LineTriangulatorNames()) {
        const LineTriangulation result = FindLineTriangulator(name)(track.views);
        ASSERT_TRUE(result.ok()) << name << " views " << views << ": " << result.message;
        EXPECT_LT(QuasiRiemannianLineDistance(result.line, track.truth), 1e-9) << name << " views " << views;
      }
    }
  }
}

TEST(LineTriangulatorsTest, TwoViewAlgebraicOptimumIsDegenerateSoTwoViewsUsePlanes) {
  // Why the two-view special case exists: with two views the smallest eigenvalues of A are (near) zero
  // twice over, and the unconstrained algebraic minimiser passes through a camera centre.
  std::mt19937_64 rng(9);
  const testing::RandomTrack track = testing::MakeRandomTrack(&rng, 2, 0.5, 10);
  AlgebraicLineProblem problem;
  std::string message;
  ASSERT_EQ(BuildAlgebraicLineProblem(track.views, &problem, &message), TriangulationStatus::kOk);
  const OptaSolution raw = SolveOpta(problem.A);
  EXPECT_GT(QuasiRiemannianLineDistance(problem.ToWorld(PluckerLine(raw.line)), track.truth), 0.1);
  const LineTriangulation planes = FindLineTriangulator("opta")(track.views);
  ASSERT_TRUE(planes.ok());
  EXPECT_LT(QuasiRiemannianLineDistance(planes.line, track.truth), 0.01);
}

TEST(LineTriangulatorsTest, OptaNeverCostsMoreThanLinaOnNoisyTracks) {
  std::mt19937_64 rng(10);
  for (int trial = 0; trial < 2000; ++trial) {
    const testing::RandomTrack track = testing::MakeRandomTrack(&rng, 3 + trial % 10, 1.5, 20);
    const LineTriangulation lina = FindLineTriangulator("lina")(track.views);
    const LineTriangulation opta = FindLineTriangulator("opta")(track.views);
    ASSERT_TRUE(lina.ok() && opta.ok());
    EXPECT_LE(opta.algebraic_cost, lina.algebraic_cost * (1.0 + 1e-12));
    EXPECT_LT(opta.duality_gap, 1e-12);
  }
}

class BadInputTest : public ::testing::TestWithParam<std::string> {};

TEST_P(BadInputTest, ClearStatusAndMessage) {
  const LineTriangulator triangulate = FindLineTriangulator(GetParam());
  std::mt19937_64 rng(12);
  const testing::RandomTrack good = testing::MakeRandomTrack(&rng, 4, 0.5, 5);

  auto expect = [&](const std::vector<LineObservation>& views, TriangulationStatus status, const std::string& text) {
    const LineTriangulation result = triangulate(views);
    EXPECT_EQ(result.status, status) << result.message;
    EXPECT_NE(result.message.find(text), std::string::npos) << "message: " << result.message;
    EXPECT_TRUE(result.line.coords().allFinite());
  };

  std::vector<LineObservation> nan_point = good.views;
  nan_point[2].points[1].x() = std::numeric_limits<double>::quiet_NaN();
  expect(nan_point, TriangulationStatus::kFailed, "view 2: measurement is not finite");

  std::vector<LineObservation> inf_camera = good.views;
  inf_camera[1].P(0, 0) = std::numeric_limits<double>::infinity();
  expect(inf_camera, TriangulationStatus::kFailed, "view 1: camera matrix is not finite");

  expect({good.views[0]}, TriangulationStatus::kFailed, "at least 2 views, got 1");
  expect({}, TriangulationStatus::kFailed, "at least 2 views, got 0");

  std::vector<LineObservation> one_point = good.views;
  for (Eigen::Vector2d& x : one_point[3].points) x = one_point[3].points[0];
  expect(one_point, TriangulationStatus::kDegenerate, "view 3: measurements do not span a line");

  std::vector<LineObservation> same_center = good.views;
  for (LineObservation& v : same_center) v.P = good.views[0].P;
  expect(same_center, TriangulationStatus::kDegenerate, "camera centres coincide");

  // A line through every camera centre: every camera is on the line, so each sees it as one point.
  std::vector<LineObservation> through_centers;
  const Eigen::Vector3d origin(0, 0, 0);
  const Eigen::Vector3d dir = Eigen::Vector3d(1, 2, 0.5).normalized();
  for (int i = 0; i < 3; ++i) {
    LineObservation v;
    v.P = LookAtCamera(origin + (4.0 + 2.0 * i) * dir, origin, 500, 640, 480, Eigen::Vector3d(0, 0, 1));
    v.width = 640;
    v.height = 480;
    for (double t : {-1.0, 0.0, 1.0}) v.points.push_back((v.P * (origin + t * dir).homogeneous()).hnormalized());
    through_centers.push_back(v);
  }
  expect(through_centers, TriangulationStatus::kDegenerate, "measurements do not span a line");

  std::vector<LineObservation> no_size = good.views;
  no_size[0].width = 0.0;
  expect(no_size, TriangulationStatus::kFailed, "view 0: image size");
}

INSTANTIATE_TEST_SUITE_P(AllMethods, BadInputTest, ::testing::Values("lin", "lina", "opta", "opta-enum"));

}  // namespace
}  // namespace plucker
