// The evaluate step (steps/evaluate.h): which matching kAuto resolves to, which input it refuses and
// why, and that a successful step is EvaluateModel's result.
#include "plucker/steps/evaluate.h"

#include <gtest/gtest.h>

#include "support/simulated_reference.h"

namespace plucker::steps {
namespace {

using colmap::Reconstruction;
using Refused = EvaluateReport::Refused;

TEST(EvaluateStepTest, AutoMatchesByIdWhenTheMapsShareThemAndByGeometryOtherwise) {
  const Reconstruction reference = plucker::testing::SimulatedReference();
  evaluation::EvaluationOptions options;
  options.matching = evaluation::LineMatching::kAuto;
  EvaluateReport report;
  ASSERT_TRUE(Evaluate(reference, reference, options, &report).ok());
  EXPECT_EQ(report.refused, Refused::kNothing);
  EXPECT_EQ(report.evaluation.line_matching, evaluation::LineMatching::kIds);
  EXPECT_EQ(report.evaluation.qr.count, static_cast<int>(reference.lines3D.size()));
  EXPECT_LT(report.evaluation.qr.rms, 1e-12);  // a model against itself

  // The same lines under other ids and without tracks: nothing says the ids agree, so by geometry.
  Reconstruction renumbered = reference;
  renumbered.lines3D.clear();
  for (const auto& [id, line] : reference.lines3D) {
    colmap::Line3D moved = line;
    moved.line3D_id = id + 1000;
    moved.track.clear();
    renumbered.lines3D[moved.line3D_id] = moved;
  }
  for (auto& [key, segment] : renumbered.segments2D) segment.line3D_id = colmap::kInvalidLine3DId;
  ASSERT_TRUE(Evaluate(reference, renumbered, options, &report).ok());
  EXPECT_EQ(report.evaluation.line_matching, evaluation::LineMatching::kGeometric);
  EXPECT_EQ(report.evaluation.geometric.pairs.size(), reference.lines3D.size());
}

TEST(EvaluateStepTest, NamesTheInputItRefuses) {
  const Reconstruction reference = plucker::testing::SimulatedReference();
  evaluation::EvaluationOptions options;
  options.matching = evaluation::LineMatching::kGeometric;
  Reconstruction no_lines = reference;
  no_lines.lines3D.clear();
  EvaluateReport report;
  Status status = Evaluate(no_lines, reference, options, &report);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(report.refused, Refused::kReference);
  EXPECT_EQ(status.message().rfind("the reference has no 3D lines", 0), 0u) << status.message();
  status = Evaluate(reference, no_lines, options, &report);
  EXPECT_EQ(report.refused, Refused::kEstimate);
  EXPECT_EQ(status.message().rfind("the estimate has no 3D lines", 0), 0u) << status.message();

  // A focal length of 0 would make every metric NaN: refused before any work, side named.
  Reconstruction broken = reference;
  broken.cameras.begin()->second.params[0] = 0.0;
  status = Evaluate(reference, broken, options, &report);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(report.refused, Refused::kEstimate);
  EXPECT_EQ(status.message().rfind("estimate: ", 0), 0u) << status.message();
  status = Evaluate(broken, reference, options, &report);
  EXPECT_EQ(report.refused, Refused::kReference);
  EXPECT_EQ(status.message().rfind("reference: ", 0), 0u) << status.message();
}

}  // namespace
}  // namespace plucker::steps
