// `plucker match-lines` run as a user would: on simulated models, on VGG's model house with its own
// segments (tracks removed), and on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <tuple>

#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/evaluation/line_track_scoring.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"

namespace plucker::testing {
namespace {

namespace fs = std::filesystem;

class MatchLinesCliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = plucker::testing::FreshTestDirectory("plucker_match_lines"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files[entry.path().string()] = ReadWholeFile(entry.path());
  }
  return files;
}

TEST_F(MatchLinesCliTest, MatchesASimulatedModelThenTriangulateBuildsTheLines) {
  ASSERT_EQ(RunPlucker("simulate --quiet --views 8 --lines 40 --output " + Path("sim")).status, 0);
  const auto before = Snapshot(Path("sim/input"));
  const CommandResult run = RunPlucker("match-lines --input " + Path("sim/input") + " --output " + Path("matched"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("replaced by the matched ones"), std::string::npos) << run.output;  // simulate's tracks
  EXPECT_NE(run.output.find("tracks:"), std::string::npos) << run.output;
  EXPECT_EQ(Snapshot(Path("sim/input")), before);  // inputs are never written
  colmap::Reconstruction matched;
  ASSERT_TRUE(colmap::ReadModel(Path("matched"), &matched).ok());
  EXPECT_TRUE(matched.lines3D.empty());
  colmap::LineMatches matches;
  const Status status = colmap::ReadLineMatches(Path("matched/line_matches.txt"), matched, &matches);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_FALSE(matches.empty());
  // Exact segments of 40 lines: the simulation's tracks come back (scored against its LINE3D_IDs).
  colmap::Reconstruction truth;
  ASSERT_TRUE(colmap::ReadModel(Path("sim/input"), &truth).ok());
  std::map<std::pair<colmap::image_t, colmap::segment_t>, colmap::line3D_t> labels;
  for (const auto& [key, segment] : truth.segments2D) labels[key] = segment.line3D_id;
  colmap::Reconstruction reference;
  ASSERT_TRUE(colmap::ReadModel(Path("sim/reference"), &reference).ok());
  const evaluation::TrackScore score =
      evaluation::ScoreLineTracks(matched, evaluation::LabelsFromTruth(labels, reference.lines3D), &matches);
  EXPECT_GE(score.TrackPrecision(), 0.99) << score.Summary();
  EXPECT_GE(score.recovered, 36) << score.Summary();

  // --polarity: the simulator draws every segment p1 → p2 as its line runs, so the rule rejects pairs
  // (the report counts them) and no true one: the same tracks come back.
  const CommandResult oriented =
      RunPlucker("match-lines --polarity --input " + Path("sim/input") + " --output " + Path("oriented"));
  ASSERT_EQ(oriented.status, 0) << oriented.output;
  EXPECT_EQ(oriented.output.find(" 0 by polarity"), std::string::npos) << oriented.output;
  EXPECT_NE(run.output.find(" 0 by polarity"), std::string::npos) << run.output;
  colmap::Reconstruction oriented_model;
  ASSERT_TRUE(colmap::ReadModel(Path("oriented"), &oriented_model).ok());
  colmap::LineMatches oriented_matches;
  ASSERT_TRUE(colmap::ReadLineMatches(Path("oriented/line_matches.txt"), oriented_model, &oriented_matches).ok());
  const evaluation::TrackScore oriented_score = evaluation::ScoreLineTracks(
      oriented_model, evaluation::LabelsFromTruth(labels, reference.lines3D), &oriented_matches);
  EXPECT_GE(oriented_score.TrackPrecision(), 0.99) << oriented_score.Summary();
  EXPECT_GE(oriented_score.recovered, score.recovered) << oriented_score.Summary();

  ASSERT_EQ(RunPlucker("triangulate --quiet --input " + Path("matched") + " --output " + Path("lines")).status, 0);
  colmap::Reconstruction lines;
  ASSERT_TRUE(colmap::ReadModel(Path("lines"), &lines).ok());
  EXPECT_GE(lines.lines3D.size(), 36u);
}

// VGG's own segments with their tracks removed: match-lines rebuilds tracks that agree with VGG's.
TEST_F(MatchLinesCliTest, ModelHouseTracksFromVggSegments) {
  const std::string data = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/model_house";
  if (!fs::exists(data)) GTEST_SKIP() << "VGG data not found at " << data << " (../shared is absent)";
  ASSERT_EQ(RunPlucker("import-vgg --quiet --input " + data + " --output " + Path("house")).status, 0);
  colmap::Reconstruction vgg, reference;
  ASSERT_TRUE(colmap::ReadModel(Path("house/input"), &vgg).ok());
  ASSERT_TRUE(colmap::ReadModel(Path("house/reference"), &reference).ok());
  // The segments once each (import-vgg writes a segment once per track it is in), in no track.
  colmap::Reconstruction stripped = vgg;
  stripped.lines3D.clear();
  stripped.segments2D.clear();
  std::set<std::tuple<colmap::image_t, double, double, double, double>> seen;
  for (const auto& [key, segment] : vgg.segments2D) {
    if (!seen.insert({key.first, segment.p1.x(), segment.p1.y(), segment.p2.x(), segment.p2.y()}).second) continue;
    colmap::LineSegment2D s = segment;
    s.line3D_id = colmap::kInvalidLine3DId;
    stripped.segments2D[key] = s;
  }
  ASSERT_TRUE(colmap::WriteModel(Path("stripped"), stripped, colmap::ModelFormat::kText).ok());
  const CommandResult run = RunPlucker("match-lines --input " + Path("stripped") + " --output " + Path("matched"));
  ASSERT_EQ(run.status, 0) << run.output;
  colmap::Reconstruction matched;
  ASSERT_TRUE(colmap::ReadModel(Path("matched"), &matched).ok());
  colmap::LineMatches matches;
  ASSERT_TRUE(colmap::ReadLineMatches(Path("matched/line_matches.txt"), matched, &matches).ok());
  const evaluation::SegmentLabels labels = evaluation::LabelSegmentsOnReference(vgg, reference.lines3D, matched);
  EXPECT_EQ(labels.lines.size(), 26u);  // VGG's 30 rows, duplicates merged
  const evaluation::TrackScore score = evaluation::ScoreLineTracks(matched, labels, &matches);
  // Measured (docs/line_matching.md): track precision 0.946, pairwise 0.948, 23 of 26 lines.
  EXPECT_GE(score.TrackPrecision(), 0.90) << score.Summary();
  EXPECT_GE(score.PairPrecision(), 0.90) << score.Summary();
  EXPECT_GE(score.MatchPrecision(), 0.95) << score.Summary();
  EXPECT_GE(score.recovered, 22) << score.Summary();
  // run maps a model's own segments as they are: VGG's, drawn by hand, run either way, so they are not
  // matched by orientation (RunOptions::polarity_with_images is for the segments run detects).
  const CommandResult mapped = RunPlucker("run --no-refine --input " + Path("stripped") + " --output " + Path("run"));
  ASSERT_EQ(mapped.status, 0) << mapped.output;
  EXPECT_NE(mapped.output.find(", 0 by polarity;"), std::string::npos) << mapped.output;
}

TEST_F(MatchLinesCliTest, BadInputIsExplained) {
  // No segments.
  ASSERT_EQ(RunPlucker("simulate --quiet --views 4 --lines 0 --output " + Path("nolines")).status, 0);
  CommandResult run = RunPlucker("match-lines --input " + Path("nolines/input") + " --output " + Path("a"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find("has no 2D segments"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("detect-lines"), std::string::npos) << run.output;
  // No points: the frustum fallback, said so, and tracks all the same.
  ASSERT_EQ(RunPlucker("simulate --quiet --views 8 --lines 30 --points 0 --output " + Path("nopoints")).status, 0);
  run = RunPlucker("match-lines --input " + Path("nopoints/input") + " --output " + Path("b"));
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("no 3D points: neighbour views from overlapping viewing frusta"), std::string::npos)
      << run.output;
  colmap::Reconstruction matched;
  ASSERT_TRUE(colmap::ReadModel(Path("b"), &matched).ok());
  std::set<colmap::line3D_t> tracks;
  for (const auto& [key, segment] : matched.segments2D) {
    if (segment.HasLine3D()) tracks.insert(segment.line3D_id);
  }
  EXPECT_GE(tracks.size(), 25u);
  // A missing model.
  run = RunPlucker("match-lines --input " + Path("absent") + " --output " + Path("c"));
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.output.find(Path("absent")), std::string::npos) << run.output;
}

}  // namespace
}  // namespace plucker::testing
