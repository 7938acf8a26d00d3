// Poorly determined lines kept out of the cameras' solve (steps::Refine, HoldOutApplies; the measure is
// model/poorly_determined_lines.h): on a simulated scene with perturbed poses, lines cut down to the two
// views that determine them worst are held out, have no influence on the cameras at all (the same
// cameras, bit for bit, as without them), and are re-fitted to the solved cameras afterwards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "plucker/ceres/line_ml.h"
#include "plucker/model/model_views.h"
#include "plucker/model/poorly_determined_lines.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/steps/refine.h"
#include "plucker/steps/triangulate.h"
#include "support/posed_box.h"

namespace plucker::steps {
namespace {

using colmap::Reconstruction;

Reconstruction TriangulatedBox() {
  const simulation::SimulationOptions options = testing::PosedBoxOptions(150, 60, 3);
  Reconstruction input, reference;
  std::string error;
  EXPECT_TRUE(simulation::SimulateModels(options, &input, &reference, &error)) << error;
  TriangulateReport triangulation;
  EXPECT_TRUE(Triangulate(TriangulateOptions(), &input, &triangulation).ok());
  return input;
}

struct Cut {
  colmap::line3D_t line = 0;
  colmap::LineTrackElement a, b;
  double relative_sigma = 0.0;
};

// Per line, the pair of its views that determines it worst; the `count` worst of those.
std::vector<Cut> WorstTwoViewCuts(const Reconstruction& model, size_t count) {
  const model::ImageProjections projections = model::MakeImageProjections(model);
  std::vector<Cut> cuts;
  for (const auto& [id, line] : model.lines3D) {
    Cut worst;
    for (size_t i = 0; i < line.track.size(); ++i) {
      for (size_t j = i + 1; j < line.track.size(); ++j) {
        colmap::Line3D two = line;
        two.track = {line.track[i], line.track[j]};
        const double sigma = model::ModelLineConditioning(model, projections, two).relative_sigma;
        if (std::isfinite(sigma) && sigma > worst.relative_sigma) worst = {id, line.track[i], line.track[j], sigma};
      }
    }
    if (worst.relative_sigma > 0.0) cuts.push_back(worst);
  }
  std::sort(cuts.begin(), cuts.end(), [](const Cut& x, const Cut& y) { return x.relative_sigma > y.relative_sigma; });
  cuts.resize(std::min(cuts.size(), count));
  return cuts;
}

// Adds, for each cut, a new line seen by copies of its two segments (new segment ids); returns the ids.
std::vector<colmap::line3D_t> AddTwoViewLines(const std::vector<Cut>& cuts, Reconstruction* model) {
  std::vector<colmap::line3D_t> ids;
  colmap::line3D_t next = model->lines3D.rbegin()->first + 1;
  for (const Cut& cut : cuts) {
    colmap::Line3D line = model->lines3D.at(cut.line);
    line.line3D_id = next;
    line.track.clear();
    for (const colmap::LineTrackElement& element : {cut.a, cut.b}) {
      colmap::LineSegment2D segment = model->segments2D.at({element.image_id, element.segment_id});
      colmap::segment_t free_id = 0;
      for (const auto& [key, existing] : model->segments2D) {
        if (key.first == element.image_id) free_id = std::max(free_id, key.second + 1);
      }
      segment.segment_id = free_id;
      segment.line3D_id = next;
      model->segments2D[{element.image_id, free_id}] = segment;
      line.track.push_back({element.image_id, free_id});
    }
    model->lines3D.emplace(next, line);
    ids.push_back(next++);
  }
  return ids;
}

Reconstruction Without(Reconstruction model, const std::vector<colmap::line3D_t>& ids) {
  for (colmap::line3D_t id : ids) {
    for (const colmap::LineTrackElement& element : model.lines3D.at(id).track) {
      model.segments2D.at({element.image_id, element.segment_id}).line3D_id = colmap::kInvalidLine3DId;
    }
    model.lines3D.erase(id);
  }
  return model;
}

int SegmentsInTracks(const Reconstruction& model) {
  int segments = 0;
  for (const auto& [id, line] : model.lines3D) segments += static_cast<int>(line.track.size());
  return segments;
}

double MaxCentreShift(const Reconstruction& a, const Reconstruction& b) {
  double shift = 0.0;
  for (const auto& [id, image] : a.images) {
    shift = std::max(shift, (image.ProjectionCenter() - b.images.at(id).ProjectionCenter()).norm());
  }
  return shift;
}

BundleAdjustmentOptions PosesAndFocalFree() {
  BundleAdjustmentOptions options = DefaultRefineOptions();
  options.constant_poses = false;
  options.refine_focal_length = true;
  // An explicit loss: `auto` measures its scale on every line, held out or not.
  SetSharedLoss(ResidualLoss{RobustLoss::kCauchy, 1.0, false}, &options);
  options.num_threads = 1;  // the same sums in the same order: comparable to the last bit
  return options;
}

class RefineHoldOutTest : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = TriangulatedBox();
    const std::vector<Cut> cuts = WorstTwoViewCuts(base_, 3);
    ASSERT_EQ(cuts.size(), 3u);
    // The cuts must be poorly determined at the default limit, or the test shows nothing.
    for (const Cut& cut : cuts) ASSERT_GT(cut.relative_sigma, BundleAdjustmentOptions().max_line_sigma);
    model_ = base_;
    added_ = AddTwoViewLines(cuts, &model_);
  }
  Reconstruction base_, model_;
  std::vector<colmap::line3D_t> added_;
};

TEST_F(RefineHoldOutTest, PoorlyDeterminedLinesAreHeldOutAndDoNotTouchTheCameras) {
  Reconstruction with = model_;
  RefineReport report;
  ASSERT_TRUE(Refine(PosesAndFocalFree(), &with, &report).ok());
  const std::set<colmap::line3D_t> held(report.held_out_lines.begin(), report.held_out_lines.end());
  for (colmap::line3D_t id : added_) EXPECT_EQ(held.count(id), 1u) << "line " << id;
  EXPECT_EQ(report.max_line_sigma, BundleAdjustmentOptions().max_line_sigma);
  EXPECT_EQ(with.lines3D.size(), model_.lines3D.size());  // held out of the solve, not out of the map

  // Without the held-out lines at all: the same joint problem, so the same cameras but for rounding
  // (Ceres orders the eliminated blocks by their addresses, so the sums run in another order).
  Reconstruction without = Without(model_, report.held_out_lines);
  RefineReport without_report;
  ASSERT_TRUE(Refine(PosesAndFocalFree(), &without, &without_report).ok());
  EXPECT_TRUE(without_report.held_out_lines.empty());
  const double held_out_shift = MaxCentreShift(with, without);
  std::printf("largest centre difference from the solve without those lines: %.3e\n", held_out_shift);
  EXPECT_LT(held_out_shift, 1e-6);  // the scene is ~5 units across
  // And the joint pass saw none of their segments.
  int held_segments = 0;
  for (colmap::line3D_t id : report.held_out_lines)
    held_segments += static_cast<int>(model_.lines3D.at(id).track.size());
  EXPECT_EQ(report.summary.num_line_observations + held_segments, SegmentsInTracks(model_));
  EXPECT_EQ(without_report.summary.num_line_observations, report.summary.num_line_observations);
}

TEST_F(RefineHoldOutTest, HeldOutLinesAreRefittedToTheSolvedCameras) {
  Reconstruction refined = model_;
  RefineReport report;
  ASSERT_TRUE(Refine(PosesAndFocalFree(), &refined, &report).ok());
  ASSERT_FALSE(report.held_out_lines.empty());
  const model::ImageProjections projections = model::MakeImageProjections(refined);
  for (colmap::line3D_t id : report.held_out_lines) {
    const colmap::Line3D& line = refined.lines3D.at(id);
    EXPECT_NE(line.line.coords(), model_.lines3D.at(id).line.coords()) << "line " << id << " did not move";
    // At its own optimum for these cameras: a maximum-likelihood solve from there gains nothing.
    std::vector<LineObservation> views;
    std::string error;
    ASSERT_TRUE(model::LineTrackObservations(refined, projections, line, &views, &error)) << error;
    LineMlOptions ml;
    ml.start = line.line;
    ml.triangulation.min_plane_angle_deg = 0.0;  // as the re-fit: from this line, whatever its planes
    const LineMlResult again = RefineLineMl(views, ml);
    ASSERT_TRUE(again.triangulation.ok());
    EXPECT_LE(again.initial_cost - again.final_cost, 1e-9 * (1.0 + again.initial_cost)) << "line " << id;
  }
}

TEST_F(RefineHoldOutTest, NothingIsHeldOutAtLimitZeroOrWithTheCamerasHeld) {
  BundleAdjustmentOptions off = PosesAndFocalFree();
  off.max_line_sigma = 0.0;
  Reconstruction a = model_;
  RefineReport report;
  ASSERT_TRUE(Refine(off, &a, &report).ok());
  EXPECT_TRUE(report.held_out_lines.empty());
  EXPECT_EQ(report.max_line_sigma, 0.0);

  BundleAdjustmentOptions held = DefaultRefineOptions();  // poses and intrinsics held
  Reconstruction b = model_;
  ASSERT_TRUE(Refine(held, &b, &report).ok());
  EXPECT_TRUE(report.held_out_lines.empty());
}

// The model-level search: exactly the lines above the limit, seen in two or more views.
TEST_F(RefineHoldOutTest, TheSearchFindsTheLinesAboveTheLimit) {
  const model::ImageProjections projections = model::MakeImageProjections(model_);
  const double limit = BundleAdjustmentOptions().max_line_sigma;
  std::vector<colmap::line3D_t> expected;
  for (const auto& [id, line] : model_.lines3D) {
    if (model::ModelLineConditioning(model_, projections, line).relative_sigma > limit) expected.push_back(id);
  }
  EXPECT_EQ(model::FindPoorlyDeterminedLines(model_, limit), expected);
  for (colmap::line3D_t id : added_) EXPECT_NE(std::find(expected.begin(), expected.end(), id), expected.end());
  EXPECT_TRUE(model::FindPoorlyDeterminedLines(model_, 0.0).empty());
  EXPECT_TRUE(model::FindPoorlyDeterminedLines(model_, std::numeric_limits<double>::infinity()).empty());
}

}  // namespace
}  // namespace plucker::steps
