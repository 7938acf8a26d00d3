#include "plucker/triangulation/point_trifocal.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "plucker/geometry/projective_camera.h"
#include "plucker/triangulation/point_ml.h"
#include "plucker/triangulation/point_trifocal_dense.h"
#include "plucker/triangulation/trifocal_tensor.h"
#include "support/point_test_helpers.h"

namespace plucker {
namespace {

// |X − X_true| relative to the mean distance of the point from the camera centres.
double RelativePointError(const testing::SyntheticTrack& track, const Eigen::Vector3d& x) {
  double distance = 0.0;
  for (const PointObservation& view : track.views) distance += (track.point - CameraCenter(view.P)).norm();
  return (x - track.point).norm() / (distance / track.views.size());
}

TEST(PointTrifocalTest, NoiseFreeDataGivesTheExactPoint) {
  std::mt19937 rng(10);
  for (int m = 2; m <= 12; ++m) {
    for (int trial = 0; trial < 50; ++trial) {
      const testing::SyntheticTrack track = testing::RandomPointTrack(rng, m, 0.0);
      const PointTriangulation result = TriangulatePointTrifocal(track.views);
      ASSERT_TRUE(result.ok()) << result.message;
      EXPECT_LT(RelativePointError(track, result.point), 1e-9) << "M = " << m;
    }
  }
}

// The seed's Fig. 4a: at the ML solution, E/σ² is χ² with 2M − 3 degrees of freedom to first order.
TEST(PointTrifocalTest, FirstOrderMlExpectation) {
  for (int m : {3, 5, 10}) {
    std::mt19937 rng(100 + m);
    const double sigma = 1.0;
    double sum = 0.0;
    int count = 0;
    for (int trial = 0; trial < 1000; ++trial) {
      const testing::SyntheticTrack track = testing::RandomPointTrack(rng, m, sigma);
      const PointTriangulation result = TriangulatePointTrifocal(track.views);
      if (!result.has_point()) continue;
      sum += result.squared_error / (2 * m - 3);
      ++count;
    }
    EXPECT_GE(count, 999);
    const double mean = sum / count;
    std::printf("M = %2d: mean E/(2M-3) = %.4f px^2 (sigma^2 = %.4f)\n", m, mean, sigma * sigma);
    EXPECT_NEAR(mean / (sigma * sigma), 1.0, 0.05) << "M = " << m;
  }
}

// Relative residual of the nine trilinear constraints, scale-free in the tensor and the points.
double TrilinearResidual(const Matrix34d& a, const Matrix34d& b, const Matrix34d& c, const Eigen::Vector2d& xa,
                         const Eigen::Vector2d& xb, const Eigen::Vector2d& xc) {
  const TrifocalTensor t = TrifocalTensorFromCameras(a / a.norm(), b / b.norm(), c / c.norm());
  const double norm = std::sqrt(t[0].squaredNorm() + t[1].squaredNorm() + t[2].squaredNorm());
  const Eigen::Vector3d x = xa.homogeneous(), y = xb.homogeneous(), z = xc.homogeneous();
  return TrilinearConstraint(t, x, y, z).norm() / (norm * x.norm() * y.norm() * z.norm());
}

TEST(PointTrifocalTest, AgreesWithMlAndSatisfiesTheConstraints) {
  std::mt19937 rng(20);
  const int kTracks = 10000;
  int agree = 0, consistent = 0;
  double worst_constraint = 0.0;
  for (int trial = 0; trial < kTracks; ++trial) {
    const int m = 2 + trial % 11;
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, m, 1.0);
    std::vector<Eigen::Vector2d> corrected;
    const PointTriangulation tri = TriangulatePointTrifocal(track.views, &corrected);
    const PointTriangulation ml = TriangulatePointMl(track.views);
    if (!tri.has_point() || !ml.has_point()) continue;
    if (std::abs(tri.squared_error - ml.squared_error) < 1e-8 * ml.squared_error) ++agree;
    double residual = 0.0;
    if (m == 2) {
      // The single constraint: the epipolar one.
      const Eigen::Vector3d x0 = corrected[0].homogeneous(), x1 = corrected[1].homogeneous();
      const Matrix34d& a = track.views[0].P;
      const Matrix34d& b = track.views[1].P;
      // x1 lies on the image of the ray of x0: the epipolar line through the projections of two points on it.
      const Eigen::Vector4d c = CameraCenterHomogeneous(a);
      const Eigen::Vector4d d = a.transpose() * (a * a.transpose()).inverse() * x0;  // a point on the ray
      const Eigen::Vector3d line = (b * c).cross(b * d);
      residual = std::abs(line.dot(x1)) / (line.norm() * x1.norm());
    } else {
      for (int k = 0; k + 2 < m; ++k) {
        residual = std::max(residual, TrilinearResidual(track.views[k].P, track.views[k + 1].P, track.views[k + 2].P,
                                                        corrected[k], corrected[k + 1], corrected[k + 2]));
      }
    }
    worst_constraint = std::max(worst_constraint, residual);
    if (residual < 1e-10) ++consistent;
  }
  std::printf("agree with ml: %d / %d, constraints < 1e-10: %d, worst %.2e\n", agree, kTracks, consistent,
              worst_constraint);
  EXPECT_GE(agree, 0.999 * kTracks);
  EXPECT_GE(consistent, 0.999 * kTracks);
}

TEST(PointTrifocalTest, BandedSolveMatchesDenseTruncatedPseudoinverse) {
  std::mt19937 rng(30);
  int compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int m = 3 + trial % 10;
    const testing::SyntheticTrack track = testing::RandomPointTrack(rng, m, trial % 2 == 0 ? 1.0 : 3.0);
    std::vector<Eigen::Vector2d> banded_points, dense_points;
    const PointTriangulation banded = TriangulatePointTrifocal(track.views, &banded_points);
    const PointTriangulation dense = TriangulatePointTrifocalDense(track.views, &dense_points);
    ASSERT_TRUE(banded.has_point()) << banded.message;
    ASSERT_TRUE(dense.has_point()) << dense.message;
    EXPECT_NEAR(banded.scaled_error, dense.scaled_error, 1e-9 * dense.scaled_error) << "M = " << m;
    for (int k = 0; k < m; ++k) EXPECT_LT((banded_points[k] - dense_points[k]).norm(), 1e-7) << "M = " << m;
    EXPECT_LT((banded.point - dense.point).norm(), 1e-8 * (1.0 + dense.point.norm()));
    ++compared;
  }
  EXPECT_EQ(compared, 400);
}

struct VggCase {
  const char* dir;
  const char* name;
  double width, height;
};

TEST(PointTrifocalTest, VggRealDataBeatsTheReferencePoints) {
  const VggCase cases[] = {{"model_house", "house", 768, 576}, {"corridor", "bt", 512, 512}};
  const std::string root = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/";
  if (!std::ifstream(root + "model_house/3D/house.000.P")) GTEST_SKIP() << "VGG data not found under " << root;
  for (const VggCase& c : cases) {
    testing::VggSet set = testing::ReadVgg(root + c.dir, c.name, c.width, c.height);
    ASSERT_TRUE(set.ok) << c.name;
    set.depth_sign = testing::VggDepthSign(set);
    EXPECT_EQ(set.depth_sign, -1.0) << c.name << ": VGG's cameras have mirrored image axes";
    int cheirality_mismatch = 0, behind = 0;
    double ours = 0.0, ours_sq = 0.0, reference = 0.0, reference_sq = 0.0;
    int observations = 0, tracks = 0, failed = 0;
    for (size_t t = 0; t < set.tracks.size(); ++t) {
      const std::vector<PointObservation> views = testing::VggTrackViews(set, t);
      if (views.size() < 2) continue;
      ++tracks;
      const PointTriangulation result = TriangulatePointTrifocal(views);
      if (!result.has_point()) {
        ++failed;
        ADD_FAILURE() << c.name << " track " << t << ": " << ToString(result.status) << ": " << result.message;
        continue;
      }
      behind += result.status == PointTriangulationStatus::kBehindCamera ? 1 : 0;
      for (size_t k = 0; k < views.size(); ++k) {
        // Our flag against the one computed for the reference point, independently.
        const double ref_depth =
            set.depth_sign * views[k].P.leftCols<3>().determinant() * (views[k].P * set.reference[t].homogeneous())(2);
        if (result.behind_camera[k] != (ref_depth <= 0.0)) ++cheirality_mismatch;
        const double e = result.reprojection_errors[k];
        const double r = (ProjectPoint(views[k].P, set.reference[t]) - views[k].point).norm();
        ours += e;
        ours_sq += e * e;
        reference += r;
        reference_sq += r * r;
        ++observations;
      }
    }
    std::printf("%s: %d tracks, %d observations, mean reprojection error %.6f px (reference %.6f), RMS %.6f (%.6f)\n",
                c.name, tracks, observations, ours / observations, reference / observations,
                std::sqrt(ours_sq / observations), std::sqrt(reference_sq / observations));
    std::printf("%s: %d tracks behind a camera, %d cheirality flags differ from the reference points\n", c.name, behind,
                cheirality_mismatch);
    EXPECT_EQ(failed, 0);
    EXPECT_EQ(cheirality_mismatch, 0);
    // Up to rounding: the house reference points are already (nearly) the per-track optimum.
    EXPECT_LE(ours / observations, reference / observations * (1.0 + 1e-9)) << c.name;
    EXPECT_LE(ours_sq, reference_sq * (1.0 + 1e-9)) << c.name;
  }
}

}  // namespace
}  // namespace plucker
