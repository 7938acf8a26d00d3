#include "plucker/sim/random_draws.h"

#include <gtest/gtest.h>

#include <random>

#include "plucker/sim/trajectory_scene.h"

namespace plucker {
namespace {

// The simulators' random vectors take their draws in one documented order (last coordinate first), so
// a seed gives the same scene with every compiler. Written as Eigen::Vector2d(noise(rng), noise(rng))
// this held for GCC only (C++ leaves the order of argument evaluation unspecified; clang goes the other
// way), which the clang sanitizer build showed.
TEST(RandomDrawsTest, LastCoordinateIsDrawnFirst) {
  std::mt19937_64 rng(7), reference(7);
  std::normal_distribution<double> noise(0.0, 1.0), same(0.0, 1.0);
  const Eigen::Vector2d v = DrawVector2(noise, rng);
  const double first = same(reference), second = same(reference);
  EXPECT_EQ(v, Eigen::Vector2d(second, first));
  const Eigen::Vector3d w = DrawVector3(noise, rng);
  const double a = same(reference), b = same(reference), c = same(reference);
  EXPECT_EQ(w, Eigen::Vector3d(c, b, a));
}

// The noise of a simulated observation is the documented pair of draws, whatever the compiler.
TEST(RandomDrawsTest, SimulatedObservationsDoNotDependOnTheCompiler) {
  const TrajectoryScene scene = MakeTrajectoryScene(TrajectoryKind::kSideways, 3, 2, 0, 5);
  std::mt19937_64 rng(11), reference(11);
  const std::vector<LineObservation> noisy = ObserveTrajectorySegment(scene, scene.segments[0], 0.5, &rng);
  const std::vector<LineObservation> exact = ObserveTrajectorySegment(scene, scene.segments[0], 0.0, nullptr);
  std::normal_distribution<double> noise(0.0, 0.5);
  ASSERT_EQ(noisy.size(), exact.size());
  for (size_t i = 0; i < noisy.size(); ++i) {
    for (size_t k = 0; k < 2; ++k) {
      const double dy = noise(reference), dx = noise(reference);
      EXPECT_EQ(noisy[i].points[k], exact[i].points[k] + Eigen::Vector2d(dx, dy)) << "view " << i << " point " << k;
    }
  }
}

}  // namespace
}  // namespace plucker
