// The simulated scenes' surfaces (plucker/sim/simulated_scene.h SimulatedSceneSurface): every point and
// every segment the scene draws lies on them, which is what makes them the exact ground truth of the
// surface evaluation's tests.
#include "plucker/sim/simulated_scene.h"

#include <gtest/gtest.h>

#include <random>

#include "plucker/geometry/triangle_distance.h"

namespace plucker {
namespace {

double DistanceToSurface(const std::vector<SimulatedTriangle>& surface, const Eigen::Vector3d& x) {
  double best = 1e300;
  for (const SimulatedTriangle& t : surface) best = std::min(best, PointTriangleDistance(x, t.a, t.b, t.c));
  return best;
}

TEST(SimulatedSceneTest, PointsAndSegmentsLieOnTheSceneSurface) {
  for (const std::string name : {"planes", "box"}) {
    std::mt19937_64 rng(7);
    const SimulatedScene scene = MakeSimulatedScene(name, 8, 300, 80, &rng);
    const std::vector<SimulatedTriangle> surface = SimulatedSceneSurface(name);
    EXPECT_EQ(surface.size(), name == "planes" ? 4u : 10u);
    for (const Eigen::Vector3d& p : scene.points) EXPECT_LT(DistanceToSurface(surface, p), 1e-15) << name;
    for (const SimulatedSegment& s : scene.segments) {
      // A segment on one face: its midpoint too (a chord across two faces would leave them).
      for (double t : {0.0, 0.5, 1.0}) EXPECT_LT(DistanceToSurface(surface, s.a + t * (s.b - s.a)), 1e-15) << name;
    }
  }
  EXPECT_TRUE(SimulatedSceneSurface("volume").empty());
}

}  // namespace
}  // namespace plucker
