// The judged case for geometric line association: on VGG's model house and corridor, the map plucker
// triangulates from VGG's tracks (`plucker import-vgg` + `plucker run`), with its LINE3D_IDs shuffled
// and 20 % random extra segments, evaluated by geometry against VGG's reference lines, gives the same
// per-line d_QR as the id match on the unshuffled map and flags exactly the added segments as
// unmatched; its coverage agrees with dense sampling within the sampling bound.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/evaluation/model_evaluation.h"
#include "support/cli_runner.h"
#include "support/coverage_sampling.h"
#include "support/evaluation_helpers.h"
#include "support/line_map_edits.h"

namespace plucker::evaluation {
namespace {

namespace fs = std::filesystem;
using colmap::Reconstruction;

class GeometricVggTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    const std::string data = std::string(PLUCKER_SHARED_DIR) + "/data/vgg/" + GetParam();
    if (!fs::exists(data)) GTEST_SKIP() << "VGG data not found at " << data << " (../shared is absent)";
    dir_ = fs::temp_directory_path() /
           ("plucker_geometric_vgg_" + std::string(GetParam()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const auto imported = testing::RunPlucker("import-vgg --input " + data + " --output " + dir_.string());
    ASSERT_EQ(imported.status, 0) << imported.output;
    const auto run = testing::RunPlucker("run --quiet --input " + (dir_ / "input").string() + " --output " +
                                         (dir_ / "run").string());
    ASSERT_EQ(run.status, 0) << run.output;
    ASSERT_TRUE(colmap::ReadModel((dir_ / "reference").string(), &reference_).ok());
    ASSERT_TRUE(colmap::ReadModel((dir_ / "run").string(), &estimate_).ok());
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  fs::path dir_;
  Reconstruction reference_, estimate_;
};

std::vector<MapLine> MapLinesOf(const Reconstruction& model) {
  std::vector<MapLine> lines;
  for (const auto& [id, l] : model.lines3D) lines.push_back({l.line, l.p1, l.p2});
  return lines;
}

TEST_P(GeometricVggTest, ShuffledIdsAndRandomExtrasGiveTheIdMatchedDqr) {
  const ModelEvaluation by_id = testing::EvaluateWithMatching(reference_, estimate_, LineMatching::kIds);
  ASSERT_EQ(by_id.lines.size(), reference_.lines3D.size());
  EXPECT_EQ(testing::EvaluateWithMatching(reference_, estimate_, LineMatching::kAuto).line_matching,
            LineMatching::kIds);

  for (uint64_t seed : {1, 2, 3}) {
    std::mt19937_64 rng(seed);
    Reconstruction shuffled = estimate_;
    const auto new_id_of = testing::ShuffleLineIds(&shuffled, &rng);
    const auto added = testing::AddRandomSegments(&shuffled, 0.2, &rng);
    ASSERT_EQ(added.size(), static_cast<size_t>(std::lround(0.2 * estimate_.lines3D.size())));
    const ModelEvaluation geometric = testing::EvaluateWithMatching(reference_, shuffled, LineMatching::kGeometric);
    EXPECT_EQ(testing::EvaluateWithMatching(reference_, shuffled, LineMatching::kAuto).line_matching,
              LineMatching::kGeometric);
    const GeometricLineEvaluation& g = geometric.geometric;
    ASSERT_EQ(g.pairs.size(), by_id.lines.size()) << "seed " << seed;
    for (size_t k = 0; k < g.pairs.size(); ++k) {
      const LineComparison& expected = by_id.lines[k];
      EXPECT_EQ(g.pairs[k].reference_id, expected.id);
      EXPECT_EQ(g.pairs[k].estimate_id, new_id_of.at(expected.id)) << "reference line " << expected.id;
      EXPECT_EQ(g.pairs[k].metrics.d_qr, expected.d_qr) << "reference line " << expected.id;
    }
    EXPECT_TRUE(g.unmatched_reference.empty());
    EXPECT_EQ(std::set<colmap::line3D_t>(g.unmatched_estimate.begin(), g.unmatched_estimate.end()), added)
        << "seed " << seed;
  }
}

TEST_P(GeometricVggTest, CoverageAgreesWithDenseSamplingWithinItsBound) {
  const ModelEvaluation e = testing::EvaluateWithMatching(reference_, estimate_, LineMatching::kGeometric);
  const LineCoverage& c = e.geometric.coverage;
  // The estimate as evaluated: aligned to the reference's cameras (the identity to rounding here).
  const Alignment alignment = AlignEstimate(reference_, estimate_, AlignmentMethod::kCameras);
  ASSERT_TRUE(alignment.applied);
  const std::vector<MapLine> reference = MapLinesOf(reference_);
  const std::vector<MapLine> estimate = MapLinesOf(TransformedStructure(estimate_, alignment.reference_from_estimate));
  std::cout << GetParam() << ": scene scale " << e.geometric.scene_scale << ", reference length " << c.reference_length
            << ", estimate length " << c.estimate_length << "\n";
  for (size_t k = 0; k < c.tau.size(); ++k) {
    const double spacing = c.tau[k] / 10.0;
    const auto recall = testing::SampleCoverage(reference, estimate, c.tau[k], spacing);
    const auto precise = testing::SampleCoverage(estimate, reference, c.tau[k], spacing);
    EXPECT_NEAR(c.recall[k], recall.covered, recall.bound + 1e-12) << c.tau[k];
    EXPECT_NEAR(c.precision[k] * c.estimate_length, precise.covered, precise.bound + 1e-12) << c.tau[k];
    EXPECT_EQ(c.inliers[k], precise.touched);
    std::cout << "  tau " << c.tau[k] << ": recall " << c.recall[k] << " (" << c.recall_fraction[k]
              << " of the reference; sampled " << recall.covered << " ± " << recall.bound << "), precision "
              << c.precision[k] << " (sampled " << precise.covered / c.estimate_length << " ± "
              << precise.bound / c.estimate_length << "), inliers " << c.inliers[k] << "/" << estimate.size() << "\n";
  }
}

INSTANTIATE_TEST_SUITE_P(Vgg, GeometricVggTest, ::testing::Values("model_house", "corridor"));

}  // namespace
}  // namespace plucker::evaluation
