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
#include "plucker/colmap/sensor/camera_models.h"
#include "plucker/pipeline/model_perturbation.h"
#include "plucker/pipeline/model_simulation.h"
#include "plucker/sim/line_scene.h"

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

void BM_CostEvaluation(benchmark::State& state, int model_id, bool line) {
  const colmap::Reconstruction model = [&] {
    pipeline::SimulationOptions options;
    options.scene = "volume";
    options.views = 12;
    options.points = 300;
    options.camera_model = colmap::CameraModelIdToName(model_id);
    colmap::Reconstruction truth;
    std::string error;
    if (!pipeline::SimulateScene(options, &truth, &error)) std::abort();
    return truth;
  }();
  const colmap::Image& image = model.images.begin()->second;
  const colmap::Camera& camera = model.cameras.at(image.camera_id);
  const colmap::Line3D& line3D = model.lines3D.begin()->second;
  const colmap::Point3D& point = model.points3D.begin()->second;
  Eigen::Quaterniond q = image.cam_from_world.rotation;
  double rotation[4] = {q.w(), q.x(), q.y(), q.z()};
  double x[5];
  PluckerToOrthonormal(line3D.line.coords(), x);
  std::unique_ptr<ceres::CostFunction> cost(
      line ? CreateLineReprojectionCost(camera.model_id, Eigen::Vector2d(100, 100), Eigen::Vector2d(300, 200))
           : CreatePointReprojectionCost(camera.model_id, Eigen::Vector2d(100, 100)));
  const double* blocks[] = {rotation, image.cam_from_world.translation.data(), line ? x : point.xyz.data(),
                            camera.params.data()};
  double residuals[2];
  std::vector<double> j0(8), j1(6), j2(10), j3(2 * camera.params.size());
  double* jacobians[] = {j0.data(), j1.data(), j2.data(), j3.data()};
  for (auto _ : state) {
    cost->Evaluate(blocks, residuals, jacobians);
    benchmark::DoNotOptimize(residuals[0]);
  }
}
BENCHMARK_CAPTURE(BM_CostEvaluation, point_pinhole, 1, false);
BENCHMARK_CAPTURE(BM_CostEvaluation, point_opencv, 4, false);
BENCHMARK_CAPTURE(BM_CostEvaluation, line_pinhole, 1, true);
BENCHMARK_CAPTURE(BM_CostEvaluation, line_opencv, 4, true);

void BM_BundleAdjustSmall(benchmark::State& state) {
  pipeline::SimulationOptions options;
  options.scene = "volume";
  options.views = 12;
  options.points = 300;
  options.noise_px = 0.5;
  colmap::Reconstruction truth;
  std::string error;
  if (!pipeline::SimulateNoisyScene(options, &truth, &error)) std::abort();
  pipeline::PerturbationOptions perturbation;
  perturbation.center_shift = 0.2;
  for (auto _ : state) {
    state.PauseTiming();
    colmap::Reconstruction model = truth;
    pipeline::PerturbReconstruction(perturbation, &model);
    state.ResumeTiming();
    BundleAdjustmentOptions ba;
    ba.constant_intrinsics = true;
    benchmark::DoNotOptimize(AdjustBundle(ba, &model));
  }
}
BENCHMARK(BM_BundleAdjustSmall)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace plucker
