#include "plucker/triangulation/line_centre_guard.h"

#include <gtest/gtest.h>

#include <random>

#include "plucker/metrics/line_metrics.h"
#include "plucker/sim/trajectory_scene.h"
#include "plucker/triangulation/klein.h"
#include "plucker/triangulation/line_lin.h"
#include "plucker/triangulation/line_lina.h"
#include "plucker/triangulation/line_opta.h"
#include "plucker/triangulation/line_opta_candidates.h"
#include "plucker/triangulation/line_triangulators.h"
#include "support/test_scenes.h"

namespace plucker {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr TrajectoryKind kKinds[] = {TrajectoryKind::kSideways, TrajectoryKind::kForward,
                                     TrajectoryKind::kAlongOpticalAxis};

using TriangulatorWithOptions = LineTriangulation (*)(const std::vector<LineObservation>&,
                                                      const LineTriangulationOptions&);
struct Method {
  const char* name;
  TriangulatorWithOptions triangulate;
};
constexpr Method kMethods[] = {{"lin", &TriangulateLineLin},
                               {"lina", &TriangulateLineLina},
                               {"opta", &TriangulateLineOpta},
                               {"opta-enum", &TriangulateLineOptaEnumerate}};

// The path line (through path_point along path_direction) as a Plücker line, for an independent check
// that the scene's coplanar segments are coplanar with it.
PluckerLine PathLine(const TrajectoryScene& scene) {
  return PluckerLine::FromPointDirection(scene.path_point, scene.path_direction).Normalized();
}

TEST(LineCentreGuardTest, SceneSegmentsAreCoplanarWithThePathExactlyWhenFlagged) {
  for (TrajectoryKind kind : kKinds) {
    const TrajectoryScene scene = MakeTrajectoryScene(kind, 6, 40, 10, 1);
    ASSERT_EQ(scene.segments.size(), 40u) << ToString(kind);
    for (size_t k = 0; k < scene.segments.size(); ++k) {
      const PluckerLine line = scene.segments[k].Line();
      const double klein = std::abs(KleinForm(line.coords(), PathLine(scene).coords()));
      if (scene.coplanar[k]) {
        EXPECT_LT(klein, 1e-12) << ToString(kind) << " segment " << k;
        EXPECT_LT(PlaneAngleSpread(scene, line), 1e-9) << ToString(kind) << " segment " << k;
      } else {
        EXPECT_GT(klein, 1e-6) << ToString(kind) << " segment " << k;
      }
    }
  }
}

TEST(LineCentreGuardTest, TheRawAlgebraicOptimumIsTheCameraPath) {
  // Why the guard exists: with collinear centres the path has zero cost in every view, so the
  // unguarded OPTa optimum of a noisy track is the path itself, which passes through every centre.
  const TrajectoryScene scene = MakeTrajectoryScene(TrajectoryKind::kSideways, 6, 10, 0, 2);
  std::mt19937_64 rng(3);
  int through_centres = 0;
  for (const Segment3D& segment : scene.segments) {
    const std::vector<LineObservation> views = ObserveTrajectorySegment(scene, segment, 0.5, &rng);
    AlgebraicLineProblem problem;
    std::string message;
    ASSERT_EQ(BuildAlgebraicLineProblem(views, &problem, &message), TriangulationStatus::kOk) << message;
    EXPECT_LT(problem.PathDeviation(), 1e-12);
    int view = 0;
    if (NearestCenterDistance(problem, SolveOpta(problem.A).line, &view) < kCenterClearance) ++through_centres;
  }
  EXPECT_EQ(through_centres, 10);
}

// Every method, noise-free, on the three straight trajectories: every segment not coplanar with the path
// is recovered (d_QR < 1e-8) and every coplanar one is degenerate. A tiny plane-angle threshold so that
// only the truly coplanar segments are refused.
TEST(LineCentreGuardTest, CollinearCentresRecoverEveryLineNotCoplanarWithThePath) {
  LineTriangulationOptions options;
  options.min_plane_angle_deg = 1e-6;
  for (TrajectoryKind kind : kKinds) {
    const TrajectoryScene scene = MakeTrajectoryScene(kind, 6, 40, 10, 4);
    std::mt19937_64 rng(5);
    for (const Method& method : kMethods) {
      int recovered = 0;
      int degenerate = 0;
      for (size_t k = 0; k < scene.segments.size(); ++k) {
        const std::vector<LineObservation> views = ObserveTrajectorySegment(scene, scene.segments[k], 0.0, &rng);
        const LineTriangulation result = method.triangulate(views, options);
        const std::string where = std::string(method.name) + " " + ToString(kind) + " segment " + std::to_string(k);
        if (scene.coplanar[k]) {
          EXPECT_EQ(result.status, TriangulationStatus::kDegenerate) << where;
          EXPECT_NE(result.message.find("planes"), std::string::npos) << where << ": " << result.message;
          degenerate += result.status == TriangulationStatus::kDegenerate;
        } else {
          ASSERT_TRUE(result.ok()) << where << ": " << result.message;
          const double d_qr = QuasiRiemannianLineDistance(result.line, scene.segments[k].Line());
          EXPECT_LT(d_qr, 1e-8) << where;
          recovered += d_qr < 1e-8;
        }
      }
      EXPECT_EQ(recovered, 30) << method.name << " " << ToString(kind);
      EXPECT_EQ(degenerate, 10) << method.name << " " << ToString(kind);
    }
  }
}

// With the default threshold (1°) a segment is refused exactly when its true plane spread is below 1°:
// the coplanar ones (spread 0) and any that are nearly so.
TEST(LineCentreGuardTest, DefaultThresholdRefusesExactlyTheTracksBelowOneDegree) {
  for (TrajectoryKind kind : kKinds) {
    const TrajectoryScene scene = MakeTrajectoryScene(kind, 6, 40, 10, 6);
    std::mt19937_64 rng(7);
    int below = 0;
    for (size_t k = 0; k < scene.segments.size(); ++k) {
      const double spread = PlaneAngleSpread(scene, scene.segments[k].Line());
      if (std::abs(spread - kPi / 180.0) < 1e-6) continue;  // too close to the threshold to call
      below += spread < kPi / 180.0;
      const LineTriangulation result =
          FindLineTriangulator("opta")(ObserveTrajectorySegment(scene, scene.segments[k], 0.0, &rng));
      if (spread < kPi / 180.0) {
        EXPECT_EQ(result.status, TriangulationStatus::kDegenerate) << ToString(kind) << " segment " << k;
      } else {
        ASSERT_TRUE(result.ok()) << ToString(kind) << " segment " << k << ": " << result.message;
        EXPECT_LT(QuasiRiemannianLineDistance(result.line, scene.segments[k].Line()), 1e-8);
      }
    }
    EXPECT_GE(below, 10) << ToString(kind);
    std::cout << ToString(kind) << ": " << below - 10 << " of 30 random segments have a plane spread below 1 deg\n";
  }
}

TEST(LineCentreGuardTest, NoiseFreeNearlyCollinearCentresKeepTheExactSolution) {
  // Centres 1e-3 off a line: the path no longer has zero cost, the algebraic optimum is the true line,
  // and the path-excluded candidate (inexact here) must not replace it.
  TrajectoryScene scene = MakeTrajectoryScene(TrajectoryKind::kSideways, 6, 20, 0, 8);
  for (size_t i = 0; i < scene.cameras.size(); ++i) {
    scene.cameras[i].P.col(3) += scene.cameras[i].P.leftCols<3>() * Eigen::Vector3d(0, 0, (i % 2 ? 1e-3 : -1e-3));
  }
  std::mt19937_64 rng(9);
  for (const Segment3D& segment : scene.segments) {
    for (const Method& method : kMethods) {
      const LineTriangulation result =
          method.triangulate(ObserveTrajectorySegment(scene, segment, 0.0, &rng), LineTriangulationOptions());
      if (!result.ok()) continue;  // a plane spread below 1°
      EXPECT_LT(QuasiRiemannianLineDistance(result.line, segment.Line()), 1e-8) << method.name;
    }
  }
}

TEST(LineCentreGuardTest, NoisyCollinearTracksStayClearOfThePath) {
  for (TrajectoryKind kind : kKinds) {
    const TrajectoryScene scene = MakeTrajectoryScene(kind, 6, 40, 0, 10);
    std::mt19937_64 rng(11);
    for (const Segment3D& segment : scene.segments) {
      const std::vector<LineObservation> views = ObserveTrajectorySegment(scene, segment, 1.0, &rng);
      if (PlaneAngleSpread(scene, segment.Line()) < 2.0 * kPi / 180.0) continue;  // may be refused by the noise
      AlgebraicLineProblem problem;
      std::string message;
      ASSERT_EQ(BuildAlgebraicLineProblem(views, &problem, &message), TriangulationStatus::kOk) << message;
      for (const Method& method : kMethods) {
        const LineTriangulation result = method.triangulate(views, LineTriangulationOptions());
        ASSERT_TRUE(result.ok()) << method.name << ": " << result.message;
        int view = 0;
        EXPECT_GT(NearestCenterDistance(problem, problem.ToNormalized(result.line).coords(), &view), kCenterClearance);
        // Noise of 1 px: the line fits its observations (the path would be off by hundreds of pixels).
        EXPECT_LT(std::sqrt(LineReprojectionCost(views, result.line) / 12.0), 5.0) << method.name;
      }
    }
  }
}

TEST(LineCentreGuardTest, ASolutionThroughACentreIsReplacedInGeneralPosition) {
  // Centres in general position: a "solution" through view 0's centre is not accepted; the best pair of
  // view planes replaces it (exact on noise-free data).
  std::mt19937_64 rng(12);
  const testing::RandomTrack track = testing::MakeRandomTrack(&rng, 5, 0.0, 2);
  AlgebraicLineProblem problem;
  std::string message;
  ASSERT_EQ(BuildAlgebraicLineProblem(track.views, &problem, &message), TriangulationStatus::kOk);
  ASSERT_GT(problem.PathDeviation(), kNearlyCollinear);
  LineTriangulation fake = MakeLineTriangulation(
      problem,
      problem.ToNormalized(PluckerLine::FromPointDirection(problem.camera_center(0), Eigen::Vector3d(0.3, -0.2, 0.9)))
          .coords());
  ASSERT_TRUE(fake.ok());
  const LineTriangulation guarded = CheckAgainstCameraCenters(track.views, problem, fake);
  ASSERT_TRUE(guarded.ok()) << guarded.message;
  EXPECT_NE(guarded.note.find("centre of view 0"), std::string::npos) << guarded.note;
  EXPECT_LT(QuasiRiemannianLineDistance(guarded.line, track.truth), 1e-9);
  // A good solution passes untouched.
  const LineTriangulation good = TriangulateLineOpta(track.views);
  const LineTriangulation kept = CheckAgainstCameraCenters(track.views, problem, good);
  EXPECT_EQ(kept.line.coords(), good.line.coords());
  EXPECT_TRUE(kept.note.empty());
}

TEST(LineCentreGuardTest, PathExcludedLineIsExactAndRefusesCoplanarLines) {
  const TrajectoryScene scene = MakeTrajectoryScene(TrajectoryKind::kAlongOpticalAxis, 5, 12, 2, 13);
  std::mt19937_64 rng(14);
  LineTriangulationOptions no_threshold;
  no_threshold.min_plane_angle_deg = 0.0;  // let the coplanar tracks through to PathExcludedLine
  for (size_t k = 0; k < scene.segments.size(); ++k) {
    AlgebraicLineProblem problem;
    std::string message;
    ASSERT_EQ(BuildAlgebraicLineProblem(ObserveTrajectorySegment(scene, scene.segments[k], 0.0, &rng), no_threshold,
                                        &problem, &message),
              TriangulationStatus::kOk);
    Vector6d line;
    const bool ok = PathExcludedLine(problem, &line);
    if (scene.coplanar[k]) {
      EXPECT_FALSE(ok) << k;
    } else {
      ASSERT_TRUE(ok) << k;
      EXPECT_LT(QuasiRiemannianLineDistance(problem.ToWorld(PluckerLine(line)), scene.segments[k].Line()), 1e-8);
    }
  }
}

TEST(LineCentreGuardTest, PlaneSpreadMatchesTheScenesIndependentComputation) {
  const TrajectoryScene scene = MakeTrajectoryScene(TrajectoryKind::kForward, 6, 20, 4, 15);
  std::mt19937_64 rng(16);
  for (const Segment3D& segment : scene.segments) {
    EXPECT_NEAR(BackProjectedPlaneSpread(ObserveTrajectorySegment(scene, segment, 0.0, &rng)),
                PlaneAngleSpread(scene, segment.Line()), 1e-9);
  }
}

}  // namespace
}  // namespace plucker
