// Ceres plugin timings: ML line triangulation per line, one evaluation (residuals + Jacobians) of the
// line and point functors, and a small bundle adjustment. The COLMAP comparison and the scale run are
// one-shot programs (tools/bench/ba/plucker_ba_bench.cc).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <vector>

#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/ceres/cost_functions.h"
#include "plucker/ceres/line_ml.h"
#include "plucker/ceres/line_reprojection_cost.h"
#include "plucker/ceres/point_reprojection_cost.h"
#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/sim/line_scene.h"
#include "plucker/simulation/model_perturbation.h"
#include "plucker/simulation/model_simulation.h"

namespace plucker {
namespace {

void BM_LineMl(benchmark::State& state) {
  const LineScene scene = MakeTwoPlaneScene(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(7);
  // The same tracks as BM_LineTriangulation (bench_lines.cc), so that ml / opta is a like-for-like ratio.
  std::vector<std::vector<LineObservation>> tracks;
  for (int repeat = 0; repeat < 8; ++repeat) {
    for (const Segment3D& segment : scene.segments) tracks.push_back(ObserveSegment(scene, segment, 20, 1.0, &rng));
  }
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(TriangulateLineMl(tracks[i++ % tracks.size()]));
}
BENCHMARK(BM_LineMl)->Arg(2)->Arg(6)->Arg(12)->Unit(benchmark::kMicrosecond);

// One evaluation, residuals + every Jacobian. Layouts: "split" = the public functors' blocks (rotation,
// translation, structure, intrinsics): the point functor under autodiff, the line through
// CreateLineReprojectionCost (analytic) or its autodiff functor; "pose" = the bundle adjuster's (pose 7,
// structure, intrinsics), both analytic.
enum class CostKind { kPointAutoDiff, kLineAnalytic, kLineAutoDiff, kPointPose, kLinePose };

void BM_CostEvaluation(benchmark::State& state, int model_id, CostKind kind) {
  const colmap::Reconstruction model = [&] {
    simulation::SimulationOptions options;
    options.scene = "volume";
    options.views = 12;
    options.points = 300;
    options.camera_model = colmap::CameraModelIdToName(model_id);
    colmap::Reconstruction truth;
    std::string error;
    if (!simulation::SimulateScene(options, &truth, &error)) std::abort();
    return truth;
  }();
  const colmap::Image& image = model.images.begin()->second;
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  const colmap::Line3D& line3D = model.lines3D.begin()->second;
  const colmap::Point3D& point = model.points3D.begin()->second;
  const Eigen::Quaterniond q = image.cam_from_world.rotation;
  const Eigen::Vector3d& t = image.cam_from_world.translation;
  double rotation[4] = {q.w(), q.x(), q.y(), q.z()};
  double pose[7] = {q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z()};
  double x[5];
  PluckerToOrthonormal(line3D.line.coords(), x);
  const Eigen::Vector2d p1(100, 100), p2(300, 200);
  const bool line = kind == CostKind::kLineAnalytic || kind == CostKind::kLineAutoDiff || kind == CostKind::kLinePose;
  const bool pose_layout = kind == CostKind::kPointPose || kind == CostKind::kLinePose;
  std::unique_ptr<ceres::CostFunction> cost;
  switch (kind) {
    case CostKind::kPointAutoDiff: cost.reset(CreatePointReprojectionCost(camera.model_id, p1)); break;
    case CostKind::kLineAnalytic: cost.reset(CreateLineReprojectionCost(camera.model_id, p1, p2)); break;
    case CostKind::kLineAutoDiff: cost.reset(CreateAutoDiffLineReprojectionCost(camera.model_id, p1, p2)); break;
    case CostKind::kPointPose: cost.reset(CreateAnalyticPointReprojectionCost(camera.model_id, p1)); break;
    case CostKind::kLinePose:
      cost.reset(CreateAnalyticLineReprojectionCost(camera.model_id, PoseLayout::kPose, p1, p2));
      break;
  }
  const double* structure = line ? x : point.xyz.data();
  std::vector<const double*> blocks;
  if (pose_layout) {
    blocks = {pose, structure, camera.params.data()};
  } else {
    blocks = {rotation, t.data(), structure, camera.params.data()};
  }
  double residuals[2];
  std::vector<std::vector<double>> storage;
  std::vector<double*> jacobians;
  for (const int32_t size : cost->parameter_block_sizes()) storage.emplace_back(2 * size);
  for (auto& j : storage) jacobians.push_back(j.data());
  for (auto _ : state) {
    cost->Evaluate(blocks.data(), residuals, jacobians.data());
    benchmark::DoNotOptimize(residuals[0]);
  }
}
BENCHMARK_CAPTURE(BM_CostEvaluation, point_pinhole, 1, CostKind::kPointAutoDiff);
BENCHMARK_CAPTURE(BM_CostEvaluation, point_opencv, 4, CostKind::kPointAutoDiff);
BENCHMARK_CAPTURE(BM_CostEvaluation, line_pinhole, 1, CostKind::kLineAnalytic);
BENCHMARK_CAPTURE(BM_CostEvaluation, line_opencv, 4, CostKind::kLineAnalytic);
BENCHMARK_CAPTURE(BM_CostEvaluation, line_autodiff_pinhole, 1, CostKind::kLineAutoDiff);
BENCHMARK_CAPTURE(BM_CostEvaluation, line_autodiff_opencv, 4, CostKind::kLineAutoDiff);
BENCHMARK_CAPTURE(BM_CostEvaluation, pose_point_pinhole, 1, CostKind::kPointPose);
BENCHMARK_CAPTURE(BM_CostEvaluation, pose_point_opencv, 4, CostKind::kPointPose);
BENCHMARK_CAPTURE(BM_CostEvaluation, pose_line_pinhole, 1, CostKind::kLinePose);
BENCHMARK_CAPTURE(BM_CostEvaluation, pose_line_opencv, 4, CostKind::kLinePose);

void BM_BundleAdjustSmall(benchmark::State& state) {
  simulation::SimulationOptions options;
  options.scene = "volume";
  options.views = 12;
  options.points = 300;
  options.noise_px = 0.5;
  colmap::Reconstruction truth;
  std::string error;
  if (!simulation::SimulateNoisyScene(options, &truth, &error)) std::abort();
  simulation::PerturbationOptions perturbation;
  perturbation.center_shift = 0.2;
  for (auto _ : state) {
    state.PauseTiming();
    colmap::Reconstruction model = truth;
    simulation::PerturbReconstruction(perturbation, &model);
    state.ResumeTiming();
    BundleAdjustmentOptions ba;
    ba.constant_intrinsics = true;
    benchmark::DoNotOptimize(AdjustBundle(ba, &model));
  }
}
BENCHMARK(BM_BundleAdjustSmall)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace plucker
