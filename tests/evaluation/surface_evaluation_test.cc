// A line map against dense ground truth (plucker/evaluation/surface_evaluation.h) on the simulator's
// scenes, whose surfaces are known exactly: the walls as a mesh, and dense samples of them as a cloud.
#include "plucker/evaluation/surface_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "plucker/simulation/model_simulation.h"
#include "support/surface_scenes.h"

namespace plucker::evaluation {
namespace {

using colmap::Reconstruction;
using Eigen::Vector3d;

Reconstruction Scene(const std::string& name) {
  simulation::SimulationOptions options;
  options.scene = name;
  options.lines = 60;
  Reconstruction truth;
  std::string error;
  EXPECT_TRUE(simulation::SimulateScene(options, &truth, &error)) << error;
  return truth;
}

SurfaceEvaluation Evaluate(const Reconstruction& model, const ReferenceSurface& surface,
                           const SurfaceEvaluationOptions& options) {
  SurfaceEvaluation e;
  std::string error;
  EXPECT_TRUE(EvaluateAgainstSurface(model, surface, options, &e, &error)) << error;
  return e;
}

int Views(const colmap::Line3D& line) {
  std::set<colmap::image_t> images;
  for (const auto& element : line.track) images.insert(element.image_id);
  return static_cast<int>(images.size());
}

// The unit normal of the planes scene's wall a line lies on (x = 0 or y = 0).
Vector3d WallNormal(const colmap::Line3D& line) {
  return std::abs(line.p1.x()) < 1e-12 && std::abs(line.p2.x()) < 1e-12 ? Vector3d::UnitX() : Vector3d::UnitY();
}

constexpr double kExact = 1e-12;

TEST(SurfaceEvaluationTest, TheReferenceMapScoresItsWholeLengthAndPrecisionOne) {
  for (const std::string scene : {"planes", "box"}) {
    const Reconstruction truth = Scene(scene);
    // The mesh of the walls, and samples 1 cm apart (every wall point within 0.71 cm of one).
    const ReferenceSurface mesh = plucker::testing::SimulatedSurfaceMesh(scene);
    const ReferenceSurface cloud = ReferenceSurface::FromPoints(plucker::testing::SimulatedSurfaceSamples(scene, 0.01));
    double total = 0.0;
    int kept = 0;
    for (const auto& [id, line] : truth.lines3D) {
      if (Views(line) >= 4) total += (line.p2 - line.p1).norm(), ++kept;
    }
    ASSERT_GT(kept, 20) << scene;
    for (const ReferenceSurface* surface : {&mesh, &cloud}) {
      for (int samples : {0, 1000}) {
        SurfaceEvaluationOptions options;
        options.tau = {0.0075, 0.02, 0.05};
        options.samples = samples;
        const SurfaceEvaluation e = Evaluate(truth, *surface, options);
        EXPECT_EQ(e.lines, static_cast<int>(truth.lines3D.size()));
        EXPECT_EQ(e.kept, kept);
        EXPECT_TRUE(e.min_views_applied);
        EXPECT_NEAR(e.kept_length, total, kExact);
        for (size_t k = 0; k < options.tau.size(); ++k) {
          EXPECT_NEAR(e.recall[k], total, kExact) << scene << " tau " << options.tau[k];
          EXPECT_EQ(e.precision[k], 1.0);
          EXPECT_NEAR(e.length_precision[k], 1.0, kExact);
          EXPECT_EQ(e.inliers[k], kept);
        }
        if (surface == &mesh) {
          EXPECT_LT(e.distance.rms, 1e-12) << "the lines lie on the walls";
        }
      }
    }
  }
}

TEST(SurfaceEvaluationTest, AMapShiftedByAKnownDistanceScoresTheExpectedFractions) {
  const Reconstruction truth = Scene("planes");
  const ReferenceSurface mesh = plucker::testing::SimulatedSurfaceMesh("planes");
  const double spacing = 0.01;
  const ReferenceSurface cloud =
      ReferenceSurface::FromPoints(plucker::testing::SimulatedSurfaceSamples("planes", spacing));
  // Every line moved off its wall by d (into the room): wholly within τ ≥ d of the mesh, not at all below.
  // For the cloud the nearest sample is √(d² + r²) away, r ≤ spacing/√2 in the wall: wholly within once
  // τ ≥ √(d² + spacing²/2), nowhere while τ < d.
  const double d = 0.03;
  Reconstruction shifted = truth;
  for (auto& [id, line] : shifted.lines3D) {
    const Vector3d n = WallNormal(line);
    line.p1 += d * n;
    line.p2 += d * n;
  }
  double total = 0.0;
  for (const auto& [id, line] : truth.lines3D) {
    if (Views(line) >= 4) total += (line.p2 - line.p1).norm();
  }
  SurfaceEvaluationOptions options;
  options.unit = SurfaceUnit::kMm;  // the scene read as metres: τ = 10, 29, 31, 40 mm
  options.tau = {10, 29, 31, 40};
  SurfaceEvaluation e = Evaluate(shifted, mesh, options);
  EXPECT_EQ(e.tau_model, (std::vector<double>{0.01, 0.029, 0.031, 0.04}));
  for (size_t k = 0; k < 4; ++k) {
    const bool within = e.tau_model[k] >= d;
    EXPECT_NEAR(e.recall[k], within ? total : 0.0, kExact) << e.tau[k];
    EXPECT_EQ(e.precision[k], within ? 1.0 : 0.0);
  }
  EXPECT_NEAR(e.distance.median, d, kExact);
  e = Evaluate(shifted, cloud, options);
  EXPECT_EQ(e.recall[0], 0.0);
  EXPECT_EQ(e.recall[1], 0.0);
  ASSERT_GE(0.04, std::sqrt(d * d + spacing * spacing / 2));
  EXPECT_NEAR(e.recall[3], total, kExact);

  // Every line tilted off its wall: p1 stays, p2 moves by h along the wall's normal, so the distance grows
  // linearly, t·h, and exactly the fraction min(1, τ/h) of the (new) length is within τ of the mesh
  // (the other wall is at least 0.1 away, more than every τ below h).
  const double h = 0.1;
  Reconstruction tilted = truth;
  double tilted_total = 0.0;
  for (auto& [id, line] : tilted.lines3D) {
    line.p2 += h * WallNormal(line);
    if (Views(line) >= 4) tilted_total += (line.p2 - line.p1).norm();
  }
  options.unit = SurfaceUnit::kModel;
  options.tau = {0.01, 0.025, 0.05, 0.2};
  for (int samples : {0, 1000}) {
    options.samples = samples;
    e = Evaluate(tilted, mesh, options);
    for (size_t k = 0; k < options.tau.size(); ++k) {
      const double fraction = std::min(1.0, options.tau[k] / h);
      // Sampled: the midpoints (i + 0.5)/1000 ≤ τ/h, exactly the same share here (τ/h a multiple of 1/1000).
      EXPECT_NEAR(e.recall[k], fraction * tilted_total, samples == 0 ? kExact : 1e-9) << options.tau[k];
      EXPECT_NEAR(e.length_precision[k], fraction, 1e-12);
      EXPECT_EQ(e.precision[k], 1.0) << "every line touches the wall at p1";
    }
    for (const SurfaceLine& line : e.per_line) EXPECT_NEAR(line.distance, 0.0, kExact);
  }
}

TEST(SurfaceEvaluationTest, TrackLengthsFilterAndBinTheLines) {
  Reconstruction truth = Scene("planes");
  const ReferenceSurface mesh = plucker::testing::SimulatedSurfaceMesh("planes");
  // Cut the tracks to 1, 2, 3, ... images in turn, and give one line an image twice.
  int k = 0;
  std::vector<int> expected_bins(7, 0);
  int fewer = 0, kept = 0;
  for (auto& [id, line] : truth.lines3D) {
    const int keep = 1 + (k++ % 8);
    if (static_cast<int>(line.track.size()) > keep) line.track.resize(keep);
    if (k == 5) line.track.push_back(line.track.front());  // a repeated image: still one view
    const int views = Views(line);
    if (views < 2) ++fewer;
    else ++expected_bins[views <= 4 ? views - 2 : views <= 9 ? 3 : views <= 19 ? 4 : views <= 49 ? 5 : 6];
    if (views >= 4) ++kept;
  }
  SurfaceEvaluationOptions options;
  SurfaceEvaluation e = Evaluate(truth, mesh, options);
  EXPECT_EQ(e.tau_model, (std::vector<double>{0.001, 0.005, 0.01})) << "LIMAP's Hypersim thresholds";
  EXPECT_EQ(e.kept, kept);
  EXPECT_EQ(e.fewer_than_2_views, fewer);
  ASSERT_EQ(e.track_lengths.size(), 7u);
  int binned = 0;
  for (size_t b = 0; b < 7; ++b) {
    EXPECT_EQ(e.track_lengths[b].lines, expected_bins[b]) << b;
    EXPECT_EQ(e.track_lengths[b].min_views, TrackLengthBinStarts()[b]);
    binned += e.track_lengths[b].lines;
  }
  EXPECT_EQ(binned + fewer, e.lines);
  EXPECT_EQ(e.track_lengths[3].max_views, 9);
  EXPECT_EQ(e.track_lengths[6].max_views, -1);
  for (const SurfaceLine& line : e.per_line) EXPECT_EQ(line.kept, line.views >= 4) << line.id;
  // min_views 0 keeps them all; a map without any track cannot be filtered and keeps them all too.
  options.min_views = 0;
  EXPECT_EQ(Evaluate(truth, mesh, options).kept, e.lines);
  options.min_views = 4;
  for (auto& [id, line] : truth.lines3D) line.track.clear();
  e = Evaluate(truth, mesh, options);
  EXPECT_FALSE(e.min_views_applied);
  EXPECT_NE(e.min_views_not_applied.find("no line of the estimate has a track"), std::string::npos);
  EXPECT_EQ(e.kept, e.lines);
  EXPECT_EQ(e.fewer_than_2_views, e.lines);
}

TEST(SurfaceEvaluationTest, NoKeptLineIsNaNNotZeroAndBadOptionsAreRefused) {
  Reconstruction truth = Scene("planes");
  const ReferenceSurface mesh = plucker::testing::SimulatedSurfaceMesh("planes");
  SurfaceEvaluationOptions options;
  options.min_views = 1000;
  const SurfaceEvaluation e = Evaluate(truth, mesh, options);
  EXPECT_EQ(e.kept, 0);
  EXPECT_TRUE(std::isnan(e.precision[0]));
  EXPECT_TRUE(std::isnan(e.length_precision[0]));
  EXPECT_EQ(e.recall[0], 0.0);
  SurfaceEvaluation unused;
  std::string error;
  options.tau = {0.01, -1.0};
  EXPECT_FALSE(EvaluateAgainstSurface(truth, mesh, options, &unused, &error));
  EXPECT_EQ(error, "tau -1: the distances must be positive and finite");
  options.tau = {};
  EXPECT_FALSE(EvaluateAgainstSurface(truth, ReferenceSurface(), options, &unused, &error));
  EXPECT_EQ(error, "the reference surface is empty (no points or triangles)");
  // The surface's own check.
  EXPECT_TRUE(CheckSurfaceForComputation(mesh).ok());
  const Status far = CheckSurfaceForComputation(ReferenceSurface::FromPoints({{0, 0, 0}, {1, 2e100, 0}}));
  EXPECT_EQ(far.message(), "point 1: coordinate 2e+100 is not finite or beyond ±1e100");
}

TEST(SurfaceEvaluationTest, ResultsDoNotDependOnTheThreadCount) {
  Reconstruction truth = Scene("box");
  for (auto& [id, line] : truth.lines3D) line.p2 += Vector3d(0.01, -0.02, 0.015);
  const ReferenceSurface cloud = ReferenceSurface::FromPoints(plucker::testing::SimulatedSurfaceSamples("box", 0.02));
  SurfaceEvaluationOptions options;
  options.tau = {0.005, 0.02};
  options.num_threads = 1;
  const SurfaceEvaluation one = Evaluate(truth, cloud, options);
  options.num_threads = 4;
  const SurfaceEvaluation four = Evaluate(truth, cloud, options);
  EXPECT_EQ(one.recall, four.recall);
  ASSERT_EQ(one.per_line.size(), four.per_line.size());
  for (size_t i = 0; i < one.per_line.size(); ++i) EXPECT_EQ(one.per_line[i].within, four.per_line[i].within);
  EXPECT_GT(one.recall[1], 0.0);
  EXPECT_LT(one.length_precision[1], 1.0);
}

}  // namespace
}  // namespace plucker::evaluation
