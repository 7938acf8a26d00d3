#include "plucker/ceres/orthonormal_line_manifold.h"

#include <ceres/manifold_test_utils.h>
#include <gmock/gmock.h>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <random>

#include "plucker/metrics/line_metrics.h"
#include "support/test_scenes.h"

namespace plucker {
namespace {

constexpr double kTolerance = 1e-9;

Eigen::VectorXd Ambient(const PluckerLine& line) {
  Eigen::VectorXd x(kOrthonormalLineAmbientSize);
  EXPECT_TRUE(PluckerToOrthonormal(line.coords(), x.data()));
  return x;
}

Eigen::VectorXd RandomDelta(std::mt19937_64* rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd delta(kOrthonormalLineTangentSize);
  for (int i = 0; i < kOrthonormalLineTangentSize; ++i) delta(i) = u(*rng);
  return delta;
}

void ExpectInvariants(const Eigen::VectorXd& x, const Eigen::VectorXd& delta, const Eigen::VectorXd& y) {
  using namespace ceres;  // NOLINT: the Ceres matchers and their Vector/Matrix types are unqualified
  const OrthonormalLineManifold manifold;
  EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, y, kTolerance);
}

TEST(OrthonormalLineManifoldTest, InvariantsHoldAtRandomLines) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd x = Ambient(testing::RandomLine(&rng, 3.0));
    const Eigen::VectorXd y = Ambient(testing::RandomLine(&rng, 3.0));
    ExpectInvariants(x, RandomDelta(&rng, 1.0), y);
  }
}

TEST(OrthonormalLineManifoldTest, InvariantsHoldThroughTheOriginAndAtInfinity) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    // m = 0: a line through the origin.
    const PluckerLine through_origin =
        PluckerLine::FromPointDirection(Eigen::Vector3d::Zero(), testing::RandomUnit(&rng));
    ASSERT_EQ(through_origin.moment().norm(), 0.0);
    const Eigen::VectorXd x = Ambient(through_origin);
    EXPECT_NEAR(x(4), M_PI / 2, 1e-15);
    ExpectInvariants(x, RandomDelta(&rng, 1.0), Ambient(testing::RandomLine(&rng)));
    // A step that starts exactly at m = 0 and another line through the origin.
    const Eigen::VectorXd y =
        Ambient(PluckerLine::FromPointDirection(Eigen::Vector3d::Zero(), testing::RandomUnit(&rng)));
    ExpectInvariants(x, RandomDelta(&rng, 0.5), y);
    // d = 0: a line at infinity.
    Vector6d at_infinity = Vector6d::Zero();
    at_infinity.head<3>() = testing::RandomUnit(&rng);
    ExpectInvariants(Ambient(PluckerLine(at_infinity)), RandomDelta(&rng, 1.0), x);
  }
}

TEST(OrthonormalLineManifoldTest, PlusIsSmoothAtTheOrigin) {
  // Plus at m = 0 with a tiny step moves the line by the step's size, in every direction.
  std::mt19937_64 rng(3);
  const Eigen::VectorXd x = Ambient(PluckerLine::FromPointDirection(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()));
  const OrthonormalLineManifold manifold;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd delta = RandomDelta(&rng, 1e-6);
    Eigen::VectorXd moved(kOrthonormalLineAmbientSize);
    ASSERT_TRUE(manifold.Plus(x.data(), delta.data(), moved.data()));
    const double change = (OrthonormalToPluckerVector(moved.data()) - OrthonormalToPluckerVector(x.data())).norm();
    EXPECT_TRUE(std::isfinite(change));
    EXPECT_LE(change, 2.0 * delta.norm());
  }
}

TEST(OrthonormalLineManifoldTest, RoundTripsPluckerCoordinates) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 1000; ++trial) {
    const double radius = std::pow(10.0, std::uniform_real_distribution<double>(-6, 6)(rng));
    const PluckerLine line = testing::RandomLine(&rng, radius);
    double x[kOrthonormalLineAmbientSize];
    ASSERT_TRUE(PluckerToOrthonormal(3.0 * line.coords(), x));
    // Same sign, unit norm.
    EXPECT_LT((OrthonormalToPluckerVector(x) - line.coords()).norm(), 1e-12) << radius;
  }
  double x[kOrthonormalLineAmbientSize];
  EXPECT_FALSE(PluckerToOrthonormal(Vector6d::Zero(), x));
  Vector6d nan = Vector6d::Ones();
  nan(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(PluckerToOrthonormal(nan, x));
}

TEST(OrthonormalLineManifoldTest, UpdateIsTheBartoliSturmUpdate) {
  // Plus is U·exp([δ]ₓ), W·R(δ₄), checked against rotation matrices built independently.
  std::mt19937_64 rng(5);
  const OrthonormalLineManifold manifold;
  for (int trial = 0; trial < 20; ++trial) {
    const PluckerLine line = testing::RandomLine(&rng, 2.0);
    const Eigen::VectorXd x = Ambient(line);
    const Eigen::VectorXd delta = RandomDelta(&rng, 0.7);
    Eigen::VectorXd moved(kOrthonormalLineAmbientSize);
    ASSERT_TRUE(manifold.Plus(x.data(), delta.data(), moved.data()));
    const Eigen::Vector3d m = line.moment(), d = line.direction();
    Eigen::Matrix3d U;
    U << m.normalized(), d.normalized(), m.cross(d).normalized();
    const Eigen::Vector3d omega = delta.head<3>();
    const Eigen::Matrix3d U_new = U * Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
    Eigen::Matrix2d W;
    W << m.norm(), -d.norm(), d.norm(), m.norm();
    const Eigen::Matrix2d W_new = W * Eigen::Rotation2Dd(delta(3)).toRotationMatrix();
    Vector6d expected;
    expected << W_new(0, 0) * U_new.col(0), W_new(1, 0) * U_new.col(1);
    EXPECT_LT((OrthonormalToPluckerVector(moved.data()) - expected).norm(), 1e-12);
  }
}

// The checks above are only worth something if they can fail: a manifold whose PlusJacobian is off by
// 1e-6 must be caught, also at m = 0.
class SlightlyWrongManifold : public OrthonormalLineManifold {
 public:
  bool PlusJacobian(const double* x, double* jacobian) const override {
    OrthonormalLineManifold::PlusJacobian(x, jacobian);
    jacobian[2] += 1e-6;
    return true;
  }
};

void CheckSlightlyWrongManifold() {
  using namespace ceres;  // NOLINT
  const SlightlyWrongManifold manifold;
  const Eigen::VectorXd x = Ambient(PluckerLine::FromPointDirection(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY()));
  const Eigen::VectorXd delta = Eigen::VectorXd::Constant(kOrthonormalLineTangentSize, 0.1);
  EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, x, delta, x, kTolerance);
}

TEST(OrthonormalLineManifoldTest, TheChecksCatchAWrongJacobian) {
  EXPECT_NONFATAL_FAILURE(CheckSlightlyWrongManifold(), "");
}

}  // namespace
}  // namespace plucker
