#include "plucker/model/model_line_outliers.h"

#include <gtest/gtest.h>

#include "plucker/model/model_line_triangulation.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/triangulation/line_triangulators.h"

namespace plucker::model {
namespace {

colmap::Reconstruction Triangulated(int views) {
  simulation::SimulationOptions options;
  options.views = views;
  options.lines = 20;
  options.noise_px = 0.2;
  colmap::Reconstruction input, reference;
  std::string error;
  EXPECT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  TriangulateModelLines(FindLineTriangulator("opta"), &input);
  return input;
}

TEST(ModelLineOutliersTest, SegmentsTheLineMissesAreDropped) {
  colmap::Reconstruction model = Triangulated(8);
  const size_t lines = model.lines3D.size();
  ASSERT_GT(lines, 10u);
  // One segment of the first line moved 6 px sideways (both endpoints, along the image x axis).
  const colmap::Line3D& line = model.lines3D.begin()->second;
  const colmap::LineTrackElement moved = line.track[0];
  colmap::LineSegment2D& segment = model.segments2D.at({moved.image_id, moved.segment_id});
  segment.p1.y() += 6.0;
  segment.p2.y() += 6.0;
  const colmap::line3D_t id = line.line3D_id;
  const size_t track_size = line.track.size();  // `line` goes with lines3D below
  const LineOutlierReport report = DropLineOutliers(3.0, 3, &model);
  EXPECT_EQ(report.segments_dropped, 1);
  EXPECT_EQ(report.tracks_dropped, 0);
  EXPECT_TRUE(model.lines3D.empty());
  EXPECT_FALSE(model.segments2D.at({moved.image_id, moved.segment_id}).HasLine3D());
  // The rest keep their tracks, ready to triangulate again.
  EXPECT_EQ(TriangulateModelLines(FindLineTriangulator("opta"), &model).triangulated, static_cast<int>(lines));
  EXPECT_EQ(model.lines3D.at(id).track.size(), track_size - 1);
}

TEST(ModelLineOutliersTest, TracksLeftTooShortAreDissolved) {
  colmap::Reconstruction model = Triangulated(3);
  int three_view_tracks = 0;
  for (const auto& [id, line] : model.lines3D) three_view_tracks += line.track.size() == 3;
  ASSERT_GT(three_view_tracks, 0);
  // With a threshold no segment passes every track is dissolved.
  const LineOutlierReport none = DropLineOutliers(-1.0, 3, &model);
  EXPECT_GT(none.segments_dropped, 0);
  for (const auto& [key, segment] : model.segments2D) EXPECT_FALSE(segment.HasLine3D());

  model = Triangulated(3);
  const colmap::Line3D& line = model.lines3D.begin()->second;
  ASSERT_EQ(line.track.size(), 3u);
  colmap::LineSegment2D& segment = model.segments2D.at({line.track[0].image_id, line.track[0].segment_id});
  segment.p1.x() += 40.0;
  segment.p1.y() += 40.0;
  const colmap::LineTrackElement other = line.track[1];
  const LineOutlierReport report = DropLineOutliers(3.0, 3, &model);
  EXPECT_EQ(report.segments_dropped, 1);
  EXPECT_EQ(report.tracks_dropped, 1);
  EXPECT_EQ(report.segments_freed, 2);
  EXPECT_FALSE(model.segments2D.at({other.image_id, other.segment_id}).HasLine3D());
}

}  // namespace
}  // namespace plucker::model
