#include "plucker/triangulation/trifocal_tensor.h"

#include <gtest/gtest.h>

#include "support/point_test_helpers.h"

namespace plucker {
namespace {

double TensorNorm(const TrifocalTensor& t) {
  return std::sqrt(t[0].squaredNorm() + t[1].squaredNorm() + t[2].squaredNorm());
}

TEST(TrifocalTensorTest, Eq34MatchesThe243TermSum) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 100; ++trial) {
    TrifocalTensor t;
    for (auto& slice : t) slice = Eigen::Matrix3d::NullaryExpr([&] { return g(rng); });
    const Eigen::Vector3d x(g(rng), g(rng), g(rng)), y(g(rng), g(rng), g(rng)), z(g(rng), g(rng), g(rng));
    EXPECT_LT((TrilinearConstraint(t, x, y, z) - TrilinearConstraintNaive(t, x, y, z)).norm(), 1e-12);
  }
}

// HZ Eq. (17.12) entry by entry with a generic determinant, against the shared-minor expansion.
TEST(TrifocalTensorTest, MatchesDeterminantDefinition) {
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  Matrix34d cam[3];
  for (auto& p : cam) p = Matrix34d::NullaryExpr([&] { return g(rng); });
  const TrifocalTensor t = TrifocalTensorFromCameras(cam[0], cam[1], cam[2]);
  for (int i = 0; i < 3; ++i) {
    for (int q = 0; q < 3; ++q) {
      for (int r = 0; r < 3; ++r) {
        Eigen::Matrix4d m;
        int row = 0;
        for (int k = 0; k < 3; ++k)
          if (k != i) m.row(row++) = cam[0].row(k);
        m.row(2) = cam[1].row(q);
        m.row(3) = cam[2].row(r);
        EXPECT_NEAR(t[i](q, r), (i % 2 == 0 ? 1.0 : -1.0) * m.determinant(), 1e-12);
      }
    }
  }
}

TEST(TrifocalTensorTest, ExactCorrespondencesSatisfyTheConstraints) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 100; ++trial) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 3, 0.0);
    const TrifocalTensor t = TrifocalTensorFromCameras(track.views[0].P, track.views[1].P, track.views[2].P);
    Eigen::Vector3d x[3];
    for (int k = 0; k < 3; ++k) x[k] = track.views[k].point.homogeneous();
    const double scale = TensorNorm(t) * x[0].norm() * x[1].norm() * x[2].norm();
    EXPECT_LT(TrilinearConstraint(t, x[0], x[1], x[2]).norm(), 1e-12 * scale);
    // A wrong third point violates them.
    const Eigen::Vector3d off = x[2] + Eigen::Vector3d(5.0, -3.0, 0.0);
    EXPECT_GT(TrilinearConstraint(t, x[0], x[1], off).norm(), 1e-9 * scale);
    // Fundamental matrix of the first pair.
    const Eigen::Matrix3d f = FundamentalFromCameras(track.views[0].P, track.views[1].P);
    EXPECT_LT(std::abs(x[1].dot(f * x[0])), 1e-12 * f.norm() * x[0].norm() * x[1].norm());
  }
}

TEST(TrifocalTensorTest, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 3, 1.0);
  const TrifocalTensor t = TrifocalTensorFromCameras(track.views[0].P, track.views[1].P, track.views[2].P);
  Eigen::Vector3d x[3];
  for (int k = 0; k < 3; ++k) x[k] = track.views[k].point.homogeneous();
  TrilinearValues f;
  TrilinearJacobian jac;
  LinearizeTrilinear(t, x[0], x[1], x[2], &f, &jac);
  for (int c = 0; c < 6; ++c) {
    const double h = 1e-3;
    Eigen::Vector3d plus[3] = {x[0], x[1], x[2]}, minus[3] = {x[0], x[1], x[2]};
    plus[c / 2](c % 2) += h;
    minus[c / 2](c % 2) -= h;
    TrilinearValues fp, fm;
    TrilinearJacobian unused;
    LinearizeTrilinear(t, plus[0], plus[1], plus[2], &fp, &unused);
    LinearizeTrilinear(t, minus[0], minus[1], minus[2], &fm, &unused);
    // Trilinear: the central difference is exact up to rounding.
    EXPECT_LT((jac.col(c) - (fp - fm) / (2 * h)).norm(), 1e-7 * jac.norm()) << c;
  }
}

// The four-constraint linearisation is the top-left block of the nine-constraint one.
TEST(TrifocalTensorTest, FourConstraintsAreTheTopLeftBlock) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, 3, 2.0);
    const TrifocalTensor t = TrifocalTensorFromCameras(track.views[0].P, track.views[1].P, track.views[2].P);
    Eigen::Vector3d x[3];
    for (int k = 0; k < 3; ++k)
      x[k] = Eigen::Vector3d(track.views[k].point.x() / 1000, track.views[k].point.y() / 1000, 1);
    TrilinearValues f9;
    TrilinearJacobian j9;
    TrilinearValues4 f4;
    TrilinearJacobian4 j4;
    LinearizeTrilinear(t, x[0], x[1], x[2], &f9, &j9);
    LinearizeTrilinear4(t, x[0], x[1], x[2], &f4, &j4);
    const int rows[4] = {0, 1, 3, 4};  // 3p + q for p, q ∈ {0, 1}
    for (int r = 0; r < 4; ++r) {
      EXPECT_NEAR(f4(r), f9(rows[r]), 1e-12 * (1.0 + f9.norm()));
      EXPECT_LT((j4.row(r) - j9.row(rows[r])).norm(), 1e-12 * (1.0 + j9.norm()));
    }
  }
}

}  // namespace
}  // namespace plucker
