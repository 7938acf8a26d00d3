#include "plucker/simulation/simulated_detections.h"

#include <gtest/gtest.h>

#include "plucker/geometry/projective_camera.h"
#include "plucker/model/model_views.h"
#include "support/line_matching_scenes.h"

namespace plucker::simulation {
namespace {

using matching::testing::Scene;
using matching::testing::SimulateDetections;

// Distance (pinhole pixels) of a segment's endpoints from the projection of a 3D line.
double Distance(const colmap::Reconstruction& model, const colmap::LineSegment2D& s, const PluckerLine& line) {
  const colmap::Image& image = model.images.at(s.image_id);
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  const Eigen::Vector3d l = ProjectLine(model::PinholeProjection(camera, image), line);
  return std::max(std::abs(l.dot(model::ToPinholeImage(camera, s.p1).homogeneous())),
                  std::abs(l.dot(model::ToPinholeImage(camera, s.p2).homogeneous())));
}

TEST(SimulatedDetectionsTest, TruthSegmentsLieOnTheirLinesAndClutterIsCounted) {
  DetectionSimulationOptions options;
  options.noise_px = 0.0;
  const SimulatedDetections sim = SimulateDetections(Scene("box", 6, 40, "SIMPLE_RADIAL"), options);
  int twins = 0;
  for (const auto& [id, line] : sim.lines) twins += id > 40;
  EXPECT_GT(twins, 0);
  size_t clutter = 0;
  for (const auto& [key, segment] : sim.model.segments2D) {
    EXPECT_FALSE(segment.HasLine3D());
    const auto truth = sim.truth.find(key);
    if (truth == sim.truth.end()) {
      ++clutter;
      continue;
    }
    // Noise-free pieces (truncated, fragmented) still lie on the image of their line.
    EXPECT_LT(Distance(sim.model, segment, sim.lines.at(truth->second).line), 1e-6);
  }
  EXPECT_EQ(clutter, sim.model.images.size() * options.clutter_per_image);
  EXPECT_TRUE(sim.model.lines3D.empty());
  // Twins image about twin_offset_px beside their originals: the median over twins of the distance to
  // the nearest original line (another line may pass nearer a particular twin segment).
  std::vector<double> nearest;
  for (const auto& [id, line] : sim.lines) {
    if (id <= 40 || line.track.empty()) continue;
    const colmap::LineSegment2D& s = sim.model.segments2D.at({line.track[0].image_id, line.track[0].segment_id});
    double d = 1e9;
    for (const auto& [original_id, original] : sim.lines) {
      if (original_id <= 40) d = std::min(d, Distance(sim.model, s, original.line));
    }
    nearest.push_back(d);
  }
  ASSERT_FALSE(nearest.empty());
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  EXPECT_GT(nearest[nearest.size() / 2], 0.5 * options.twin_offset_px);
  EXPECT_LT(nearest[nearest.size() / 2], 2.0 * options.twin_offset_px);
}

TEST(SimulatedDetectionsTest, SameSeedSameDetections) {
  const DetectionSimulationOptions options;
  const SimulatedDetections a = SimulateDetections(Scene("planes", 4, 20), options);
  const SimulatedDetections b = SimulateDetections(Scene("planes", 4, 20), options);
  EXPECT_EQ(a.model.segments2D, b.model.segments2D);
  EXPECT_EQ(a.truth, b.truth);
}

TEST(SimulatedDetectionsTest, BadOptionsAreRefused) {
  colmap::Reconstruction truth;
  std::string error;
  ASSERT_TRUE(SimulateScene(Scene("planes", 3, 5), &truth, &error));
  SimulatedDetections out;
  DetectionSimulationOptions bad;
  bad.miss_probability = 1.5;
  EXPECT_FALSE(SimulateLineDetections(truth, bad, &out, &error));
  truth.lines3D.clear();
  EXPECT_FALSE(SimulateLineDetections(truth, DetectionSimulationOptions(), &out, &error));
  EXPECT_NE(error.find("no 3D lines"), std::string::npos);
}

}  // namespace
}  // namespace plucker::simulation
