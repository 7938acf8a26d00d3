#include "plucker/evaluation/geometric_line_evaluation.h"

#include <gtest/gtest.h>

#include <random>

#include "plucker/evaluation/model_evaluation.h"
#include "plucker/simulation/model_perturbation.h"
#include "plucker/simulation/model_simulation.h"
#include "support/evaluation_helpers.h"
#include "support/line_map_edits.h"

namespace plucker::evaluation {
namespace {

using colmap::Reconstruction;

void Simulate(Reconstruction* input, Reconstruction* reference) {
  simulation::SimulationOptions options;
  options.noise_px = 0.0;
  std::string error;
  ASSERT_TRUE(simulation::SimulateModels(options, input, reference, &error)) << error;
}

// The reference with each line's endpoints moved by noise of σ (scene units), tracks kept.
Reconstruction Noisy(const Reconstruction& reference, double sigma, std::mt19937_64* rng) {
  Reconstruction estimate = reference;
  std::normal_distribution<double> n(0.0, sigma);
  for (auto& [id, line] : estimate.lines3D) {
    line.p1 += Eigen::Vector3d(n(*rng), n(*rng), n(*rng));
    line.p2 += Eigen::Vector3d(n(*rng), n(*rng), n(*rng));
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
  }
  return estimate;
}

TEST(GeometricLineEvaluationTest, ShuffledIdsAndExtraSegmentsGiveTheIdMatchedNumbers) {
  Reconstruction input, reference;
  Simulate(&input, &reference);
  std::mt19937_64 rng(11);
  const Reconstruction estimate = Noisy(reference, 0.002, &rng);
  Reconstruction shuffled = estimate;
  const auto new_id_of = testing::ShuffleLineIds(&shuffled, &rng);
  const auto added = testing::AddRandomSegments(&shuffled, 0.2, &rng);
  ASSERT_FALSE(added.empty());

  const ModelEvaluation by_id = testing::EvaluateWithMatching(reference, estimate, LineMatching::kAuto);
  EXPECT_EQ(by_id.line_matching, LineMatching::kIds);  // same tracks under the same ids
  const ModelEvaluation geometric = testing::EvaluateWithMatching(reference, shuffled, LineMatching::kAuto);
  ASSERT_EQ(geometric.line_matching, LineMatching::kGeometric);  // shuffled: tracks disagree
  const GeometricLineEvaluation& g = geometric.geometric;
  ASSERT_EQ(g.pairs.size(), by_id.lines.size());
  for (size_t k = 0; k < g.pairs.size(); ++k) {
    const LineComparison& expected = by_id.lines[k];  // both ascending by reference id
    EXPECT_EQ(g.pairs[k].reference_id, expected.id);
    EXPECT_EQ(g.pairs[k].estimate_id, new_id_of.at(expected.id));
    EXPECT_EQ(g.pairs[k].metrics.d_qr, expected.d_qr);  // the same computation: equal, not just close
    EXPECT_EQ(g.pairs[k].metrics.endpoint_distance, expected.endpoint_distance);
  }
  EXPECT_TRUE(g.unmatched_reference.empty());
  EXPECT_EQ(std::set<colmap::line3D_t>(g.unmatched_estimate.begin(), g.unmatched_estimate.end()), added);
  EXPECT_EQ(g.qr.rms, by_id.qr.rms);
  // Coverage: the default τ, recall of a noisy copy is high and precision is held down by the extras.
  ASSERT_EQ(g.coverage.tau.size(), 3u);
  EXPECT_NEAR(g.coverage.tau[2], 0.01 * g.scene_scale, 1e-15);
  EXPECT_TRUE(g.scale_from_cameras);
  EXPECT_GT(g.coverage.recall_fraction[2], 0.5);
  EXPECT_LT(g.coverage.precision[2], 1.0);
}

TEST(GeometricLineEvaluationTest, LineIdsSharedNeedsAgreeingTracks) {
  Reconstruction input, reference;
  Simulate(&input, &reference);
  EXPECT_TRUE(LineIdsShared(reference, reference));
  Reconstruction no_tracks = reference;
  for (auto& [id, line] : no_tracks.lines3D) line.track.clear();
  EXPECT_FALSE(LineIdsShared(reference, no_tracks));
  EXPECT_FALSE(LineIdsShared(no_tracks, no_tracks));
  Reconstruction empty = reference;
  empty.lines3D.clear();
  EXPECT_FALSE(LineIdsShared(reference, empty));
}

TEST(GeometricLineEvaluationTest, RefusesMapsWithoutLinesOrWithNonFiniteOnes) {
  Reconstruction input, reference;
  Simulate(&input, &reference);
  EvaluationOptions options;
  options.matching = LineMatching::kGeometric;
  ModelEvaluation e;
  std::string error;
  Reconstruction empty = reference;
  empty.lines3D.clear();
  EXPECT_FALSE(EvaluateModel(empty, reference, options, &e, &error));
  EXPECT_EQ(error, "the reference has no 3D lines: nothing to compare with");
  EXPECT_FALSE(EvaluateModel(reference, empty, options, &e, &error));
  EXPECT_EQ(error, "the estimate has no 3D lines: nothing to associate");
  Reconstruction bad = reference;
  bad.lines3D.begin()->second.p2.x() = NAN;
  options.alignment = AlignmentMethod::kNone;
  EXPECT_FALSE(EvaluateModel(reference, bad, options, &e, &error));
  EXPECT_NE(error.find("3D line " + std::to_string(bad.lines3D.begin()->first) + " has non-finite"), std::string::npos)
      << error;
  options.geometric.tau = {-1.0};
  EXPECT_FALSE(EvaluateModel(reference, reference, options, &e, &error));
}

TEST(GeometricLineEvaluationTest, WithoutCamerasTheScaleComesFromTheSegments) {
  Reconstruction input, reference;
  Simulate(&input, &reference);
  Reconstruction lines_only;
  lines_only.lines3D = reference.lines3D;
  for (auto& [id, line] : lines_only.lines3D) line.track.clear();
  EvaluationOptions options;
  options.matching = LineMatching::kGeometric;
  options.alignment = AlignmentMethod::kNone;
  ModelEvaluation e;
  std::string error;
  ASSERT_TRUE(EvaluateModel(lines_only, lines_only, options, &e, &error)) << error;
  EXPECT_FALSE(e.geometric.scale_from_cameras);
  EXPECT_EQ(e.geometric.pairs.size(), lines_only.lines3D.size());
  EXPECT_LT(e.geometric.qr.rms, 1e-12);
  for (double r : e.geometric.coverage.recall_fraction) EXPECT_NEAR(r, 1.0, 1e-12);
  for (double p : e.geometric.coverage.precision) EXPECT_NEAR(p, 1.0, 1e-12);
}

}  // namespace
}  // namespace plucker::evaluation
