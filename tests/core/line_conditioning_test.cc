// A line's conditioning (line_conditioning.h) against two independent computations: the closed-form
// depth uncertainty of a fronto-parallel line in a rectified pair, and a finite-difference Jacobian of
// the endpoint-to-line distances written out here; then the degenerate cases.
#include "plucker/triangulation/line_conditioning.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace plucker {
namespace {

Matrix34d Camera(double focal, const Eigen::Matrix3d& cam_from_world, const Eigen::Vector3d& centre) {
  Eigen::Matrix3d K;
  K << focal, 0.0, 320.0, 0.0, focal, 240.0, 0.0, 0.0, 1.0;
  Matrix34d Rt;
  Rt << cam_from_world, -cam_from_world * centre;
  return K * Rt;
}

Eigen::Vector2d Project(const Matrix34d& P, const Eigen::Vector3d& x) {
  const Eigen::Vector3d h = P * x.homogeneous();
  return h.hnormalized();
}

// A view of segment (p1, p2) whose measured points are its projected endpoints, moved by `offset`.
LineObservation View(const Matrix34d& P, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                     const Eigen::Vector2d& offset = Eigen::Vector2d::Zero()) {
  LineObservation view;
  view.P = P;
  view.width = 640;
  view.height = 480;
  view.points = {Project(P, p1) + offset, Project(P, p2) - offset};
  return view;
}

// A vertical line at depth Z in front of two cameras at x = ±B/2 looking down +z (a rectified pair). Its
// image in each view is the vertical line x = f·(X − cᵢ)/Z + cx, so each endpoint's depth z is measured by
// its two image x-coordinates with ∂x/∂z = −f·(X − cᵢ)/Z² = ±f·B/(2Z²): information f²B²/(2Z⁴) per
// endpoint. The segment's depth b and depth tilt β (z₁ = b − β, z₂ = b + β) then each have information
// f²B²/Z⁴, uncorrelated with the in-image translation and rotation (information 4f²/Z², smaller
// uncertainty when Z > B/2): σ = Z²/(f·B).
TEST(LineConditioningTest, RectifiedPairGivesTheStereoDepthUncertainty) {
  const double f = 800.0, B = 0.5, Z = 6.0;
  const Eigen::Vector3d p1(0.0, -1.0, Z), p2(0.0, 1.0, Z);
  const Eigen::Vector3d left(-B / 2, 0.0, 0.0), right(B / 2, 0.0, 0.0);
  const std::vector<LineObservation> views = {View(Camera(f, Eigen::Matrix3d::Identity(), left), p1, p2),
                                              View(Camera(f, Eigen::Matrix3d::Identity(), right), p1, p2)};
  const LineConditioning c = MeasureLineConditioning(p1, p2, views);
  EXPECT_EQ(c.views_used, 2);
  EXPECT_NEAR(c.sigma, Z * Z / (f * B), 1e-9 * Z * Z / (f * B));
  EXPECT_NEAR(c.depth, std::hypot(Z, B / 2), 1e-12);
  EXPECT_NEAR(c.relative_sigma, c.sigma / c.depth, 1e-15);
  // The two well-measured directions: information 4 f²/Z² (four points, ∂r = f/Z each).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(c.information);
  EXPECT_NEAR(eigen.eigenvalues()(3), 4 * f * f / (Z * Z), 1e-9 * 4 * f * f / (Z * Z));
  EXPECT_NEAR(eigen.eigenvalues()(2), 4 * f * f / (Z * Z), 1e-9 * 4 * f * f / (Z * Z));
}

// The endpoint-to-line residuals of the views for the segment moved by δ = (a, b, α, β) along the basis
// (e1, e2) of the header's convention, computed directly: project both moved endpoints, join them, and
// measure each point's distance to that line.
std::vector<double> Residuals(const std::vector<LineObservation>& views, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& p2, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2,
                              const Eigen::Vector4d& delta) {
  const Eigen::Vector3d shift = delta(0) * e1 + delta(1) * e2;
  const Eigen::Vector3d turn = delta(2) * e1 + delta(3) * e2;
  const Eigen::Vector3d q1 = p1 + shift - turn, q2 = p2 + shift + turn;
  std::vector<double> residuals;
  for (const LineObservation& view : views) {
    const Eigen::Vector2d a = Project(view.P, q1), b = Project(view.P, q2);
    const Eigen::Vector2d normal = Eigen::Vector2d(b.y() - a.y(), a.x() - b.x()).normalized();
    for (const Eigen::Vector2d& x : view.points) residuals.push_back(normal.dot(x - a));
  }
  return residuals;
}

TEST(LineConditioningTest, InformationAgreesWithFiniteDifferencesOfTheResiduals) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.5);
  const Eigen::Vector3d p1(-0.8, 0.3, 5.0), p2(0.9, -0.2, 6.5);
  std::vector<LineObservation> views;
  for (int k = 0; k < 5; ++k) {  // cameras on an arc, each turned towards the segment
    const double angle = -0.5 + 0.25 * k;
    const Eigen::Vector3d centre(3.0 * std::sin(angle), 0.2 * k, 5.5 - 3.0 * std::cos(angle));
    const Eigen::Matrix3d cam_from_world = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
    // Measured points off the line (noise), so that the residuals are not zero where J is taken.
    views.push_back(
        View(Camera(700.0 + 20 * k, cam_from_world, centre), p1, p2, Eigen::Vector2d(noise(rng), noise(rng))));
  }
  const LineConditioning c = MeasureLineConditioning(p1, p2, views);
  ASSERT_EQ(c.views_used, 5);
  // Any orthonormal basis ⟂ the direction: another one rotates (a, b) and (α, β) by the same angle,
  // an orthogonal change of δ, which keeps the eigenvalues.
  const Eigen::Vector3d u = (p2 - p1).normalized();
  const Eigen::Vector3d e1 = u.cross(Eigen::Vector3d(0.3, 0.9, 0.1)).normalized(), e2 = u.cross(e1);
  const double h = 1e-6;
  const size_t rows = Residuals(views, p1, p2, e1, e2, Eigen::Vector4d::Zero()).size();
  Eigen::MatrixXd J(rows, 4);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector4d step = h * Eigen::Vector4d::Unit(k);
    const std::vector<double> plus = Residuals(views, p1, p2, e1, e2, step);
    const std::vector<double> minus = Residuals(views, p1, p2, e1, e2, -step);
    for (size_t r = 0; r < rows; ++r) J(static_cast<Eigen::Index>(r), k) = (plus[r] - minus[r]) / (2 * h);
  }
  const Eigen::Matrix4d expected = J.transpose() * J;
  const Eigen::Vector4d want = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(expected).eigenvalues();
  const Eigen::Vector4d got = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(c.information).eigenvalues();
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(got(k), want(k), 1e-6 * want(3)) << k;
  EXPECT_NEAR(c.sigma, 1.0 / std::sqrt(want(0)), 1e-5 * c.sigma);
}

// A line in the plane of both centres (parallel to the baseline) projects to the epipolar line in each
// view: both back-projected planes are that plane, so nothing fixes the line within it.
TEST(LineConditioningTest, ALineInThePlaneOfTheCentresIsUndetermined) {
  const Eigen::Vector3d left(-0.25, 0.0, 0.0), right(0.25, 0.0, 0.0);
  const std::vector<Matrix34d> cameras = {Camera(800, Eigen::Matrix3d::Identity(), left),
                                          Camera(800, Eigen::Matrix3d::Identity(), right)};
  const Eigen::Vector3d p1(-1.0, 0.0, 6.0), p2(1.0, 0.0, 6.0);
  const LineConditioning flat = MeasureLineConditioning(p1, p2, {View(cameras[0], p1, p2), View(cameras[1], p1, p2)});
  EXPECT_TRUE(std::isinf(flat.sigma));
  EXPECT_TRUE(std::isinf(flat.relative_sigma));
  // Tilted out of that plane by 2° it is determined, but far worse than the same line turned vertical.
  const Eigen::Vector3d t1(-1.0, -std::tan(2.0 * std::acos(-1.0) / 180.0), 6.0),
      t2(1.0, std::tan(2.0 * std::acos(-1.0) / 180.0), 6.0);
  const LineConditioning tilted = MeasureLineConditioning(t1, t2, {View(cameras[0], t1, t2), View(cameras[1], t1, t2)});
  const Eigen::Vector3d v1(0.0, -1.0, 6.0), v2(0.0, 1.0, 6.0);
  const LineConditioning upright =
      MeasureLineConditioning(v1, v2, {View(cameras[0], v1, v2), View(cameras[1], v1, v2)});
  ASSERT_TRUE(std::isfinite(tilted.sigma));
  EXPECT_GT(tilted.relative_sigma, 10.0 * upright.relative_sigma);
}

TEST(LineConditioningTest, TooFewViewsACentreOnTheLineAndNoExtentGiveInfinity) {
  const Eigen::Vector3d p1(0.0, -1.0, 6.0), p2(0.0, 1.0, 6.0);
  const LineObservation one = View(Camera(800, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.25, 0, 0)), p1, p2);
  const LineConditioning single = MeasureLineConditioning(p1, p2, {one});
  EXPECT_EQ(single.views_used, 1);
  EXPECT_TRUE(std::isinf(single.relative_sigma));
  // A camera on the line itself (at y = −3 on x = 0, z = 6, looking along it) sees it as a point.
  const Eigen::Matrix3d along_y = Eigen::AngleAxisd(std::acos(-1.0) / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  LineObservation end_on;
  end_on.P = Camera(800, along_y, Eigen::Vector3d(0.0, -3.0, 6.0));
  end_on.points = {Eigen::Vector2d(320, 240), Eigen::Vector2d(321, 240)};
  EXPECT_EQ(MeasureLineConditioning(p1, p2, {one, end_on}).views_used, 1);
  EXPECT_TRUE(std::isinf(MeasureLineConditioning(p1, p1, {one, one}).sigma));
}

}  // namespace
}  // namespace plucker
