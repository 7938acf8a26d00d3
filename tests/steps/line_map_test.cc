#include "plucker/steps/line_map.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "plucker/ceres/line_ml.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/line_track_scoring.h"
#include "support/line_matching_scenes.h"

namespace plucker::steps {
namespace {

using matching::testing::Scene;
using matching::testing::SimulateDetections;

TEST(LineMapTest, SimulatedDetectionsGiveAnAccurateMap) {
  simulation::DetectionSimulationOptions detection;  // 0.5 px noise, clutter, fragments, twins
  const simulation::SimulatedDetections sim = SimulateDetections(Scene("planes", 8, 60, "OPENCV"), detection);
  colmap::Reconstruction model = sim.model;
  LineMapReport report;
  int stages = 0;
  ASSERT_TRUE(
      BuildLineMap(&model, nullptr, LineMapOptions(), &report, [&](const std::string&, int, int) { ++stages; }).ok());
  EXPECT_GT(stages, 0);
  EXPECT_TRUE(colmap::ValidateReconstruction(model).ok());
  EXPECT_EQ(model.points3D, sim.model.points3D);
  EXPECT_EQ(model.images, sim.model.images);
  EXPECT_GE(report.lines, 50);
  EXPECT_EQ(report.lines, static_cast<int>(model.lines3D.size()));
  // Every segment with a LINE3D_ID is in a line of the map.
  for (const auto& [key, segment] : model.segments2D) {
    if (segment.HasLine3D()) {
      EXPECT_EQ(model.lines3D.count(segment.line3D_id), 1u);
    }
  }
  // The endpoint noise is 0.5 px per coordinate, so the perpendicular RMS of a correct fit is ~0.5 px;
  // no member is left beyond the drop threshold.
  EXPECT_LT(report.rms_px, 0.6);
  EXPECT_NEAR(LineReprojectionRms(model), report.rms_px, 1e-12);
  EXPECT_GT(report.rms_px, 0.2);
  const evaluation::TrackScore score =
      evaluation::ScoreLineTracks(model, evaluation::LabelsFromTruth(sim.truth, sim.lines));
  EXPECT_GE(score.TrackPrecision(), 0.99) << score.Summary();
  // The lines are as accurate as lines triangulated (same method) from the true tracks: the median angle
  // to the truth line over the map's lines (each against its majority truth line) against the same over
  // the oracle's.
  auto median_angle = [&](const colmap::Reconstruction& map) {
    std::vector<double> angles;
    for (const auto& [id, line] : map.lines3D) {
      std::map<colmap::line3D_t, int> votes;
      for (const colmap::LineTrackElement& e : line.track) {
        const auto truth = sim.truth.find({e.image_id, e.segment_id});
        if (truth != sim.truth.end()) ++votes[truth->second];
      }
      if (votes.empty()) continue;
      const auto best = std::max_element(votes.begin(), votes.end(),
                                         [](const auto& a, const auto& b) { return a.second < b.second; });
      angles.push_back(LineAngle(line.line, sim.lines.at(best->first).line) * 180.0 / 3.14159265358979);
    }
    EXPECT_GE(angles.size(), 50u);
    std::sort(angles.begin(), angles.end());
    return angles.empty() ? 1e9 : angles[angles.size() / 2];
  };
  colmap::Reconstruction oracle = sim.model;
  for (auto& [key, segment] : oracle.segments2D) {
    const auto truth = sim.truth.find(key);
    if (truth != sim.truth.end()) segment.line3D_id = truth->second;
  }
  model::TriangulateModelLines(FindLineTriangulatorWithCeres("ml"), &oracle);
  const double ours = median_angle(model), best = median_angle(oracle);
  EXPECT_LT(ours, 1.2 * best + 0.05) << "median angle " << ours << " deg, true tracks " << best << " deg";
  EXPECT_NE(report.Summary().find("line reprojection RMS"), std::string::npos);
}

// The line methods' degeneracy option reaches the map's triangulation: with a threshold no pair of
// planes can meet (they are at most 90° apart) every track is degenerate, skipped and named.
TEST(LineMapTest, TheDegeneracyThresholdReachesTheTriangulation) {
  const simulation::SimulatedDetections sim =
      SimulateDetections(Scene("planes", 6, 30), simulation::DetectionSimulationOptions());
  LineMapOptions options;
  colmap::Reconstruction model = sim.model;
  LineMapReport report;
  ASSERT_TRUE(BuildLineMap(&model, nullptr, options, &report).ok());
  ASSERT_GT(report.first_triangulation.tracks, 0);
  EXPECT_LT(report.first_triangulation.degenerate.size(), static_cast<size_t>(report.first_triangulation.tracks));
  EXPECT_GT(report.lines, 0);
  options.triangulation.min_plane_angle_deg = 91.0;
  model = sim.model;
  ASSERT_TRUE(BuildLineMap(&model, nullptr, options, &report).ok());
  EXPECT_EQ(report.first_triangulation.degenerate.size(), static_cast<size_t>(report.first_triangulation.tracks));
  EXPECT_EQ(report.lines, 0);
  EXPECT_TRUE(model.lines3D.empty());
  const auto degenerate = std::count_if(report.warnings.begin(), report.warnings.end(), [](const std::string& w) {
    return w.find("degenerate") != std::string::npos && w.find("line track ") != std::string::npos;
  });
  EXPECT_GE(degenerate, report.first_triangulation.tracks);
}

TEST(LineMapTest, BadInputLeavesTheModelAlone) {
  const simulation::SimulatedDetections sim =
      SimulateDetections(Scene("planes", 4, 20), simulation::DetectionSimulationOptions());
  colmap::Reconstruction model = sim.model;
  LineMapOptions options;
  options.line_method = "nonsense";
  LineMapReport report;
  Status status = BuildLineMap(&model, nullptr, options, &report);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("nonsense"), std::string::npos);
  colmap::LineDescriptors wrong;
  wrong[1][0] = colmap::LineDescriptor{};
  status = BuildLineMap(&model, &wrong, LineMapOptions(), &report);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("image"), std::string::npos);
  EXPECT_EQ(model, sim.model);
}

// The appearance test (matching.purity_descriptor_margin, model/unlike_segments.h) at the end of step 4:
// every segment of image 1 is given a descriptor 60 bits from everyone else's (all zeros), so that in
// every track it is the one unlike the rest. With the margin it leaves every track that keeps three
// images without it; nothing else changes.
TEST(LineMapTest, MembersUnlikeTheirTrackLeaveWithTheMargin) {
  const simulation::SimulatedDetections sim =
      SimulateDetections(Scene("planes", 6, 30, "PINHOLE"), simulation::DetectionSimulationOptions());
  colmap::LineDescriptors descriptors;
  for (const auto& [key, segment] : sim.model.segments2D) {
    colmap::LineDescriptor& d = descriptors[key.first][key.second];
    d = colmap::LineDescriptor{};
    if (key.first == 1) std::fill(d.begin(), d.begin() + 8, static_cast<uint8_t>(0xFF));  // 64 bits
  }
  auto map_with_margin = [&](int margin, LineMapReport* report) {
    colmap::Reconstruction model = sim.model;
    LineMapOptions options;
    options.matching.purity_descriptor_margin = margin;
    EXPECT_TRUE(BuildLineMap(&model, &descriptors, options, report).ok());
    return model;
  };
  LineMapReport off, on;  // (the summary names the test only when it took something)
  const colmap::Reconstruction without = map_with_margin(0, &off);
  const colmap::Reconstruction with = map_with_margin(10, &on);
  EXPECT_EQ(off.unlike.segments_dropped, 0);
  EXPECT_EQ(off.Summary().find("unlike"), std::string::npos) << off.Summary();
  ASSERT_GT(on.unlike.segments_dropped, 0);
  int image1_without = 0, image1_with = 0;
  for (const auto& [key, segment] : without.segments2D) {
    const colmap::LineSegment2D& other = with.segments2D.at(key);
    if (key.first == 1) {
      image1_without += segment.HasLine3D();
      image1_with += other.HasLine3D();
    } else {
      EXPECT_EQ(segment.line3D_id, other.line3D_id) << "image " << key.first << " segment " << key.second;
    }
  }
  EXPECT_EQ(image1_with, image1_without - on.unlike.segments_dropped);
  EXPECT_EQ(with.lines3D.size(), without.lines3D.size());
  // Those left in a track are vouched for by their track's geometry (the others' line misses them less
  // than it misses the median member) or in tracks that would have kept fewer than three images.
  EXPECT_GT(on.unlike.segments_spared, 0);
  EXPECT_EQ(image1_with, on.unlike.tracks_left_whole + on.unlike.segments_spared);
  EXPECT_NE(
      on.Summary().find(std::to_string(on.unlike.segments_dropped) + " segments left their track as unlike the rest"),
      std::string::npos)
      << on.Summary();
}

// The snapshots a viewer's timeline is made of: matched, triangulated, refined, in that order, each the
// model as that stage left it; the last is the model the step returns.
TEST(LineMapTest, SnapshotsFollowTheStages) {
  const simulation::SimulatedDetections sim =
      SimulateDetections(Scene("planes", 6, 30, "PINHOLE"), simulation::DetectionSimulationOptions());
  colmap::Reconstruction model = sim.model;
  std::vector<std::string> stages;
  std::vector<colmap::Reconstruction> snapshots;
  LineMapReport report;
  ASSERT_TRUE(BuildLineMap(&model, nullptr, LineMapOptions(), &report, {},
                           [&](const std::string& stage, const colmap::Reconstruction& at) {
                             stages.push_back(stage);
                             snapshots.push_back(at);
                           })
                  .ok());
  ASSERT_EQ(stages, (std::vector<std::string>{"matched", "triangulated", "refined"}));
  // matched: tracks on the segments, no 3D lines yet.
  EXPECT_TRUE(snapshots[0].lines3D.empty());
  const auto tracked = [](const colmap::Reconstruction& m) {
    return std::count_if(m.segments2D.begin(), m.segments2D.end(), [](const auto& s) { return s.second.HasLine3D(); });
  };
  EXPECT_GT(tracked(snapshots[0]), 0);
  // triangulated: the first lines, before the outliers were dropped and the lines refined.
  EXPECT_FALSE(snapshots[1].lines3D.empty());
  EXPECT_NE(snapshots[1].lines3D, model.lines3D);
  // refined: what the step returns.
  EXPECT_EQ(snapshots[2].lines3D, model.lines3D);
  EXPECT_EQ(snapshots[2].segments2D, model.segments2D);
}

}  // namespace
}  // namespace plucker::steps
