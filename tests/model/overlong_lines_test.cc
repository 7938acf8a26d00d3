// Lines longer than the scene (overlong_lines.h): the diagonal is the points' middle 98 % box, computed
// here directly from a grid whose extent is known; a line beyond the limit goes with its segments freed.
#include "plucker/model/overlong_lines.h"

#include <gtest/gtest.h>

#include <cmath>

namespace plucker::model {
namespace {

// Points on a 10 × 10 × 10 grid over [0, 9]³ (the 1st and 99th percentiles are 0 and 9 along each
// axis: with the outlier, 1001 values, indices 0.01 × 1000 = 10 and 0.99 × 1000 = 990), one far outlier that the
// percentiles ignore, and two lines seen in one image each (segments 1 and 2).
colmap::Reconstruction Scene(double long_line_length) {
  colmap::Reconstruction model;
  colmap::point3D_t id = 1;
  for (int x = 0; x < 10; ++x) {
    for (int y = 0; y < 10; ++y) {
      for (int z = 0; z < 10; ++z) {
        colmap::Point3D point;
        point.point3D_id = id;
        point.xyz = Eigen::Vector3d(x, y, z);
        model.points3D.emplace(id++, point);
      }
    }
  }
  colmap::Point3D far;
  far.point3D_id = id;
  far.xyz = Eigen::Vector3d(1e6, 0, 0);
  model.points3D.emplace(id, far);
  for (colmap::line3D_t line_id : {1, 2}) {
    colmap::Line3D line;
    line.line3D_id = line_id;
    line.p1 = Eigen::Vector3d::Zero();
    line.p2 = Eigen::Vector3d(line_id == 1 ? 3.0 : long_line_length, 0, 0);
    line.track = {{1, static_cast<colmap::segment_t>(line_id)}};
    model.lines3D.emplace(line_id, line);
    colmap::LineSegment2D segment;
    segment.image_id = 1;
    segment.segment_id = static_cast<colmap::segment_t>(line_id);
    segment.line3D_id = line_id;
    model.segments2D.emplace(std::make_pair(colmap::image_t{1}, segment.segment_id), segment);
  }
  return model;
}

TEST(OverlongLinesTest, TheDiagonalIsThatOfThePointsMiddleBox) {
  EXPECT_NEAR(SceneDiagonal(Scene(1.0)), 9.0 * std::sqrt(3.0), 1e-12);
}

TEST(OverlongLinesTest, LinesLongerThanTheLimitLeaveWithTheirSegmentsFreed) {
  const double limit = 0.5 * 9.0 * std::sqrt(3.0);  // 7.79
  colmap::Reconstruction model = Scene(limit + 0.01);
  const OverlongLinesReport report = DropOverlongLines(0.5, &model);
  EXPECT_NEAR(report.limit, limit, 1e-12);
  EXPECT_EQ(report.lines_dropped, 1);
  EXPECT_EQ(report.segments_freed, 1);
  EXPECT_EQ(model.lines3D.count(1), 1u);
  EXPECT_EQ(model.lines3D.count(2), 0u);
  EXPECT_FALSE(model.segments2D.at({1, 2}).HasLine3D());
  EXPECT_TRUE(model.segments2D.at({1, 1}).HasLine3D());

  colmap::Reconstruction kept = Scene(limit - 0.01);
  EXPECT_EQ(DropOverlongLines(0.5, &kept).lines_dropped, 0);
  colmap::Reconstruction off = Scene(1000.0);
  EXPECT_EQ(DropOverlongLines(0.0, &off).lines_dropped, 0);
  EXPECT_EQ(off.lines3D.size(), 2u);
}

}  // namespace
}  // namespace plucker::model
