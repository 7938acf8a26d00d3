#include "plucker/matching/match_model_lines.h"

#include <gtest/gtest.h>

#include <set>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/line_track_scoring.h"
#include "support/line_matching_scenes.h"

namespace plucker::matching {
namespace {

using testing::Scene;
using testing::SimulateDetections;

// Detector-like segments (noise 0.5 px, misses, truncation, fragments, clutter, parallel twins 4 px
// away) on a simulated scene, matched and scored against the truth.
struct Matched {
  simulation::SimulatedDetections sim;
  colmap::Reconstruction model;
  LineMatchingReport report;
  evaluation::TrackScore score;
};

Matched MatchSimulated(const simulation::SimulationOptions& scene, const LineMatchingOptions& options = {},
                       bool drop_points = false) {
  Matched m;
  m.sim = SimulateDetections(scene, simulation::DetectionSimulationOptions());
  m.model = m.sim.model;
  if (drop_points) {
    m.model.points3D.clear();
    for (auto& [id, image] : m.model.images) image.points2D.clear();
  }
  EXPECT_TRUE(MatchModelLines(&m.model, nullptr, options, &m.report)) << m.report.message;
  m.score =
      evaluation::ScoreLineTracks(m.model, evaluation::LabelsFromTruth(m.sim.truth, m.sim.lines), &m.report.matches);
  return m;
}

void ExpectGoodTracks(const Matched& m, const std::string& what) {
  EXPECT_GE(m.score.TrackPrecision(), 0.98) << what << ": " << m.score.Summary();
  EXPECT_GE(m.score.PairPrecision(), 0.97) << what << ": " << m.score.Summary();
  EXPECT_GE(m.score.PairRecall(), 0.6) << what << ": " << m.score.Summary();
  EXPECT_GE(m.score.recovered, 0.95 * m.score.labels_seen) << what << ": " << m.score.Summary();
}

TEST(MatchModelLinesTest, SimulatedDetectionsGivePreciseTracks) {
  for (const char* camera : {"PINHOLE", "OPENCV"}) {
    const Matched m = MatchSimulated(Scene("planes", 8, 80, camera));
    ExpectGoodTracks(m, camera);
    EXPECT_TRUE(m.report.neighbors_from_points);
    EXPECT_TRUE(m.report.warnings.empty());
  }
}

TEST(MatchModelLinesTest, OutputIsAConsistentModelWithTracksToTriangulate) {
  const Matched m = MatchSimulated(Scene("box", 10, 60));
  EXPECT_TRUE(colmap::ValidateReconstruction(m.model).ok());
  EXPECT_TRUE(m.model.lines3D.empty());
  EXPECT_EQ(m.model.cameras, m.sim.model.cameras);
  EXPECT_EQ(m.model.images, m.sim.model.images);
  EXPECT_EQ(m.model.segments2D.size(), m.sim.model.segments2D.size());
  std::map<colmap::line3D_t, std::set<colmap::image_t>> images;
  for (const auto& [key, segment] : m.model.segments2D) {
    if (segment.HasLine3D()) images[segment.line3D_id].insert(key.first);
  }
  EXPECT_EQ(static_cast<int>(images.size()), m.report.tracks.tracks);
  for (const auto& [id, in] : images) EXPECT_GE(in.size(), 3u) << "track " << id;
  // Every match names segments of the model; its LINE3D_ID, when set, is both segments' one.
  ASSERT_FALSE(m.report.matches.empty());
  int in_tracks = 0;
  for (const colmap::LineMatch& match : m.report.matches) {
    EXPECT_LT(match.image_id1, match.image_id2);
    const colmap::LineSegment2D& a = m.model.segments2D.at({match.image_id1, match.segment_id1});
    const colmap::LineSegment2D& b = m.model.segments2D.at({match.image_id2, match.segment_id2});
    if (match.line3D_id != colmap::kInvalidLine3DId) {
      EXPECT_EQ(a.line3D_id, match.line3D_id);
      EXPECT_EQ(b.line3D_id, match.line3D_id);
      ++in_tracks;
    } else {
      EXPECT_TRUE(a.line3D_id != b.line3D_id || !a.HasLine3D());
    }
    EXPECT_GE(match.support_views, 1);
    EXPECT_GE(match.plane_angle_deg, LineMatchingOptions().min_plane_angle_deg);
  }
  EXPECT_GT(in_tracks, static_cast<int>(m.report.matches.size()) / 2);
  EXPECT_NE(m.report.Summary().find("tracks"), std::string::npos);
}

TEST(MatchModelLinesTest, SameResultForAnyThreadCount) {
  LineMatchingOptions options;
  options.num_threads = 1;
  const Matched one = MatchSimulated(Scene("planes", 8, 60), options);
  for (int threads : {2, 3, 8}) {
    options.num_threads = threads;
    const Matched many = MatchSimulated(Scene("planes", 8, 60), options);
    EXPECT_EQ(many.model.segments2D, one.model.segments2D) << threads << " threads";
    EXPECT_EQ(many.report.matches, one.report.matches) << threads << " threads";
  }
}

TEST(MatchModelLinesTest, ModelWithoutPointsFallsBackToFrustaAndSaysSo) {
  const Matched m = MatchSimulated(Scene("box", 12, 60), LineMatchingOptions(), /*drop_points=*/true);
  EXPECT_FALSE(m.report.neighbors_from_points);
  ASSERT_FALSE(m.report.warnings.empty());
  EXPECT_NE(m.report.warnings[0].find("no 3D points"), std::string::npos);
  ExpectGoodTracks(m, "no points");
}

// Lines parallel to the motion: nothing triangulates, and the report says why.
TEST(MatchModelLinesTest, LinesAlongTheMotionAreExplained) {
  simulation::SimulatedDetections sim;
  std::string error;
  ASSERT_TRUE(
      simulation::SimulateLineDetections(testing::LinesAlongTheMotion(6), testing::CleanDetections(), &sim, &error))
      << error;
  ASSERT_GT(sim.model.segments2D.size(), 100u);
  colmap::Reconstruction model = sim.model;
  LineMatchingReport report;
  ASSERT_TRUE(MatchModelLines(&model, nullptr, LineMatchingOptions(), &report)) << report.message;
  EXPECT_EQ(report.tracks.tracks, 0);
  EXPECT_GT(report.candidates.rejected_plane_angle, 0);
  bool explained = false;
  for (const std::string& warning : report.warnings) explained |= warning.find("plane angle") != std::string::npos;
  EXPECT_TRUE(explained) << report.Summary();
}

TEST(MatchModelLinesTest, DescriptorsThatDoNotMatchTheSegmentsAreRefused) {
  const simulation::SimulatedDetections sim =
      SimulateDetections(Scene("planes", 4, 20), simulation::DetectionSimulationOptions());
  colmap::LineDescriptors descriptors;
  for (const auto& [key, segment] : sim.model.segments2D) descriptors[key.first][key.second] = colmap::LineDescriptor{};
  descriptors[2].erase(descriptors[2].begin());
  colmap::Reconstruction model = sim.model;
  LineMatchingReport report;
  EXPECT_FALSE(MatchModelLines(&model, &descriptors, LineMatchingOptions(), &report));
  EXPECT_NE(report.message.find("image 2"), std::string::npos) << report.message;
  EXPECT_EQ(model, sim.model);  // untouched
}

TEST(MatchModelLinesTest, InputTracksAreReplacedWithAWarning) {
  colmap::Reconstruction input, reference;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(Scene("planes", 6, 30), &input, &reference, &error));  // input with LINE3D_IDs
  LineMatchingReport report;
  ASSERT_TRUE(MatchModelLines(&input, nullptr, LineMatchingOptions(), &report)) << report.message;
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings[0].find("replaced"), std::string::npos);
  EXPECT_GT(report.tracks.tracks, 20);
}

}  // namespace
}  // namespace plucker::matching
