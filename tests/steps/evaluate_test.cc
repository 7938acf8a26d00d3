// The evaluate step (steps/evaluate.h): which matching kAuto resolves to, which input it refuses and
// why, and that a successful step is EvaluateModel's result.
#include "plucker/steps/evaluate.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "plucker/formats/surface_obj.h"
#include "plucker/formats/surface_ply.h"
#include "support/colmap_test_util.h"
#include "support/simulated_reference.h"
#include "support/surface_scenes.h"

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

// The model in a world moved by X' = s·R·X + t: poses and structure alike.
Reconstruction Moved(const Reconstruction& model, double s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Reconstruction out = model;
  for (auto& [id, image] : out.images) {
    const Eigen::Matrix3d Rc = image.cam_from_world.RotationMatrix() * R.transpose();
    image.cam_from_world.rotation = Eigen::Quaterniond(Rc);
    image.cam_from_world.translation = s * image.cam_from_world.translation - Rc * t;
  }
  for (auto& [id, point] : out.points3D) point.xyz = s * R * point.xyz + t;
  for (auto& [id, line] : out.lines3D) {
    line.p1 = s * R * line.p1 + t;
    line.p2 = s * R * line.p2 + t;
    line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
  }
  return out;
}

TEST(EvaluateStepTest, AgainstASurfaceTheEstimateIsAlignedToTheReferenceModelFirst) {
  const Reconstruction reference = plucker::testing::SimulatedReference();
  const ReferenceSurface walls = plucker::testing::SimulatedSurfaceMesh("planes");
  const Reconstruction moved =
      Moved(reference, 2.5, Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
            Eigen::Vector3d(3, -1, 4));
  double total = 0.0;
  for (const auto& [id, line] : reference.lines3D) total += (line.p2 - line.p1).norm();
  evaluation::EvaluationOptions options;
  options.surface = &walls;
  options.surface_options.tau = {0.001};
  options.surface_options.min_views = 0;
  // With the reference model: aligned by the cameras, the lines are back on the walls.
  EvaluateReport report;
  ASSERT_TRUE(Evaluate(reference, moved, options, &report).ok());
  ASSERT_TRUE(report.evaluation.aligned);
  ASSERT_TRUE(report.evaluation.surface.evaluated);
  EXPECT_TRUE(report.evaluation.reference_model);
  EXPECT_NEAR(report.evaluation.surface.recall[0], total, 1e-9);
  // --frame normalized does not move the surface part: it is measured in the world frame.
  options.frame = evaluation::EvaluationFrame::kNormalized;
  ASSERT_TRUE(Evaluate(reference, moved, options, &report).ok());
  EXPECT_NEAR(report.evaluation.surface.recall[0], total, 1e-9);
  // Without it: taken as it is, so the moved map is off the walls.
  ASSERT_TRUE(EvaluateAgainstSurface(moved, options, &report).ok());
  EXPECT_FALSE(report.evaluation.reference_model);
  EXPECT_FALSE(report.evaluation.aligned);
  EXPECT_LT(report.evaluation.surface.recall[0], 0.1 * total);
  ASSERT_TRUE(EvaluateAgainstSurface(reference, options, &report).ok());
  EXPECT_NEAR(report.evaluation.surface.recall[0], total, 1e-12);
  // A refused estimate and a refused τ are named as such.
  Reconstruction broken = reference;
  broken.cameras.begin()->second.params[0] = 0.0;
  Status status = EvaluateAgainstSurface(broken, options, &report);
  EXPECT_EQ(report.refused, Refused::kEstimate);
  EXPECT_EQ(status.message().rfind("estimate: ", 0), 0u) << status.message();
  options.surface_options.tau = {0.0};
  status = EvaluateAgainstSurface(reference, options, &report);
  EXPECT_EQ(report.refused, Refused::kComparison);
}

TEST(EvaluateStepTest, ReadsReferenceSurfacesAsCloudsOrMeshesScaledAndChecked) {
  colmap::testing::ScratchDirectory dir;
  formats::SurfaceFile mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {1, 3, 2}};
  colmap::testing::WriteFile(dir.File("mesh.ply"), formats::SurfacePly(mesh));
  formats::SurfaceFile cloud;
  cloud.vertices = mesh.vertices;
  colmap::testing::WriteFile(dir.File("cloud.obj"), formats::SurfaceObj(cloud));
  ReferenceSurface surface;
  std::vector<std::string> notes;
  ASSERT_TRUE(ReadReferenceSurface(dir.File("mesh.ply"), SurfaceAs::kMesh, 0.0254, &surface, &notes).ok());
  EXPECT_EQ(surface.kind(), ReferenceSurface::Kind::kTriangles);
  EXPECT_EQ(surface.size(), 2u);
  EXPECT_EQ(surface.vertices()[3], Eigen::Vector3d(0.0254, 0.0254, 0));
  ASSERT_TRUE(ReadReferenceSurface(dir.File("mesh.ply"), SurfaceAs::kPoints, 1.0, &surface, &notes).ok());
  EXPECT_EQ(surface.kind(), ReferenceSurface::Kind::kPoints);
  EXPECT_EQ(surface.size(), 4u);
  EXPECT_EQ(notes, (std::vector<std::string>{"2 triangles ignored: the vertices are the point cloud"}));
  Status status = ReadReferenceSurface(dir.File("cloud.obj"), SurfaceAs::kMesh, 1.0, &surface, &notes);
  EXPECT_EQ(status.message(), dir.File("cloud.obj") + ": no faces: a point cloud, not a mesh (4 vertices)");
  status = ReadReferenceSurface(dir.File("cloud.obj"), SurfaceAs::kPoints, 1e101, &surface, &notes);
  EXPECT_EQ(status.message(),
            dir.File("cloud.obj") + ": point 1: coordinate 1e+101 is not finite or beyond ±1e100 (after the scale)");
  ASSERT_TRUE(ReadReferenceSurface(dir.File("cloud.obj"), SurfaceAs::kPoints, 1e98, &surface, &notes).ok());
  EXPECT_FALSE(ReadReferenceSurface(dir.File("cloud.obj"), SurfaceAs::kPoints, 0.0, &surface, &notes).ok());
  EXPECT_FALSE(ReadReferenceSurface(dir.File("missing.ply"), SurfaceAs::kPoints, 1.0, &surface, &notes).ok());
}

}  // namespace
}  // namespace plucker::steps
