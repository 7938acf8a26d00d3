// Bundle adjustment benchmarks that are too slow for a Google Benchmark loop (one measured run each):
//
//   plucker_ba_bench colmap [--images N] [--points N] [--threads N] [--work DIR] [--plucker_ftol X]
//     The same points-only problem (same model files, poses and points free, intrinsics fixed, same
//     tolerances, all cores) solved by Debian's `colmap bundle_adjuster` (3.8) and by plucker's bundle
//     adjuster: wall time to convergence and final cost, both costs evaluated by plucker on the two output
//     models. Skips with a message if `colmap` is not on PATH.
//   plucker_ba_bench scale [--images 200] [--points 50000] [--lines 10000] [--threads N] [--solver sparse|iterative]
//     A synthetic scene with points and lines (> 1,000,000 residuals): time to convergence and peak memory.
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/ceres/cost_functions.h"
#include "plucker/pipeline/model_perturbation.h"
#include "plucker/pipeline/model_simulation.h"
#include "plucker/colmap/io/reconstruction_io.h"

namespace plucker {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double PeakMemoryGiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / (1024.0 * 1024.0);  // ru_maxrss is in KiB on Linux
}

int IntFlag(int argc, char** argv, const std::string& name, int fallback) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (name == argv[i]) return std::atoi(argv[i + 1]);
  }
  return fallback;
}

std::string StringFlag(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (name == argv[i]) return argv[i + 1];
  }
  return fallback;
}

// ½ Σ |r|² of all point observations (no loss), evaluated with plucker's functors.
double PointCost(const colmap::Reconstruction& model) {
  double cost = 0.0;
  for (const auto& [id, point] : model.points3D) {
    for (const colmap::TrackElement& element : point.track) {
      const colmap::Image& image = model.images.at(element.image_id);
      const colmap::Camera& camera = model.cameras.at(image.camera_id);
      const Eigen::Vector2d r =
          camera.ImgFromCam(image.cam_from_world * point.xyz) - image.points2D[element.point2D_idx].xy;
      cost += 0.5 * r.squaredNorm();
    }
  }
  return cost;
}

bool HaveColmap() { return std::system("command -v colmap > /dev/null 2>&1") == 0; }

// Tolerances shared by both solvers (Ceres' defaults; COLMAP's CLI defaults are all 0).
constexpr double kFunctionTolerance = 1e-6;
constexpr double kGradientTolerance = 1e-10;
constexpr double kParameterTolerance = 1e-8;
constexpr int kMaxIterations = 100;

int RunColmapComparison(int argc, char** argv) {
  if (!HaveColmap()) {
    std::printf("SKIPPED: `colmap` is not on PATH (Debian package colmap 3.8)\n");
    return 0;
  }
  pipeline::SimulationOptions scene;
  scene.scene = "volume";
  scene.views = IntFlag(argc, argv, "--images", 100);
  scene.points = IntFlag(argc, argv, "--points", 20000);
  scene.lines = 0;
  scene.max_point_track = 8;
  scene.camera_model = "SIMPLE_RADIAL";  // COLMAP's default
  scene.noise_px = 0.5;
  scene.seed = 11;
  const int threads = IntFlag(argc, argv, "--threads", static_cast<int>(std::thread::hardware_concurrency()));
  const std::filesystem::path work = StringFlag(argc, argv, "--work", "/tmp/plucker_ba_bench_colmap");
  std::filesystem::remove_all(work);
  std::filesystem::create_directories(work / "input");
  std::filesystem::create_directories(work / "colmap");

  colmap::Reconstruction truth;
  std::string error;
  if (!pipeline::SimulateNoisyScene(scene, &truth, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  colmap::Reconstruction start = truth;
  pipeline::PerturbationOptions perturbation;
  perturbation.rotation_deg = 0.2;
  perturbation.center_shift = 0.05;
  perturbation.point_sigma = 0.02;
  pipeline::PerturbReconstruction(perturbation, &start);
  colmap::Status status = colmap::WriteModel((work / "input").string(), start, colmap::ModelFormat::kBinary);
  if (!status.ok()) {
    std::fprintf(stderr, "%s\n", status.message().c_str());
    return 1;
  }
  // Both solvers start from the same files.
  colmap::Reconstruction ours;
  status = colmap::ReadModel((work / "input").string(), &ours);
  if (!status.ok()) {
    std::fprintf(stderr, "%s\n", status.message().c_str());
    return 1;
  }
  int num_observations = 0;
  for (const auto& [id, point] : ours.points3D) num_observations += static_cast<int>(point.track.size());
  std::printf("problem: %zu images, %zu points, %d observations (%d residuals), SIMPLE_RADIAL, intrinsics fixed\n",
              ours.images.size(), ours.points3D.size(), num_observations, 2 * num_observations);
  std::printf("initial cost (plucker's evaluation): %.6e\n", PointCost(ours));

  // COLMAP.
  std::ostringstream command;
  command << "colmap bundle_adjuster --input_path " << (work / "input") << " --output_path " << (work / "colmap")
          << " --BundleAdjustment.max_num_iterations " << kMaxIterations
          << " --BundleAdjustment.function_tolerance " << kFunctionTolerance
          << " --BundleAdjustment.gradient_tolerance " << kGradientTolerance
          << " --BundleAdjustment.parameter_tolerance " << kParameterTolerance
          << " --BundleAdjustment.refine_focal_length 0 --BundleAdjustment.refine_principal_point 0"
          << " --BundleAdjustment.refine_extra_params 0 --BundleAdjustment.refine_extrinsics 1 > "
          << (work / "colmap.log") << " 2>&1";
  const Clock::time_point colmap_start = Clock::now();
  const int colmap_status = std::system(command.str().c_str());
  const double colmap_wall = Seconds(colmap_start);
  if (colmap_status != 0) {
    std::fprintf(stderr, "colmap failed (%d); see %s\n", colmap_status, (work / "colmap.log").c_str());
    return 1;
  }
  // COLMAP's own report: "Time : <s> [s]", "Iterations : <n>".
  double colmap_solver_time = -1.0;
  int colmap_iterations = -1;
  {
    std::ifstream log(work / "colmap.log");
    std::string line;
    while (std::getline(log, line)) {
      const auto colon = line.find(':');
      if (colon == std::string::npos) continue;
      if (line.find("Time") != std::string::npos) colmap_solver_time = std::atof(line.c_str() + colon + 1);
      if (line.find("Iterations") != std::string::npos) colmap_iterations = std::atoi(line.c_str() + colon + 1);
    }
  }
  colmap::Reconstruction colmap_result;
  status = colmap::ReadModel((work / "colmap").string(), &colmap_result);
  if (!status.ok()) {
    std::fprintf(stderr, "%s\n", status.message().c_str());
    return 1;
  }

  // plucker.
  BundleAdjustmentOptions options;
  options.constant_intrinsics = true;
  options.num_threads = threads;
  // --plucker_ftol: a tighter function tolerance for plucker only (to see what reaching COLMAP's last
  // digits costs); the default is the shared tolerance.
  const std::string ftol = StringFlag(argc, argv, "--plucker_ftol", "");
  options.function_tolerance = ftol.empty() ? kFunctionTolerance : std::atof(ftol.c_str());
  options.gradient_tolerance = kGradientTolerance;
  options.parameter_tolerance = kParameterTolerance;
  options.max_iterations = kMaxIterations;
  const Clock::time_point ours_start = Clock::now();
  const BundleAdjustmentSummary summary = AdjustBundle(options, &ours);
  const double ours_wall = Seconds(ours_start);
  if (!summary.ok) {
    std::fprintf(stderr, "%s\n", summary.message.c_str());
    return 1;
  }
  const double colmap_cost = PointCost(colmap_result);
  const double ours_cost = PointCost(ours);
  std::printf("COLMAP 3.8 bundle_adjuster (function tolerance %.0e): %d iterations, solver %.3f s, process wall %.3f s (incl. model I/O), "
              "final cost %.6e\n",
              kFunctionTolerance, colmap_iterations, colmap_solver_time, colmap_wall, colmap_cost);
  std::printf("plucker BundleAdjuster (function tolerance %.0e): %d iterations, solver %.3f s, build+solve wall %.3f s, final cost %.6e\n",
              options.function_tolerance, summary.iterations, summary.time_seconds, ours_wall, ours_cost);
  std::printf("plucker/COLMAP: solver time %.3f, wall time %.3f, final cost %.9f\n",
              summary.time_seconds / colmap_solver_time, ours_wall / colmap_wall, ours_cost / colmap_cost);
  return 0;
}

int RunScale(int argc, char** argv) {
  pipeline::SimulationOptions scene;
  scene.scene = "volume";
  scene.views = IntFlag(argc, argv, "--images", 200);
  scene.points = IntFlag(argc, argv, "--points", 50000);
  scene.lines = IntFlag(argc, argv, "--lines", 10000);
  scene.max_point_track = 9;  // 50,000 × 9 × 2 + 10,000 × 10 × 2 = 1,100,000 residuals
  scene.max_line_track = 10;
  scene.camera_model = "SIMPLE_RADIAL";
  scene.noise_px = 0.5;
  scene.seed = 12;
  const int threads = IntFlag(argc, argv, "--threads", static_cast<int>(std::thread::hardware_concurrency()));
  const Clock::time_point make_start = Clock::now();
  colmap::Reconstruction truth;
  std::string error;
  if (!pipeline::SimulateNoisyScene(scene, &truth, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  colmap::Reconstruction model = truth;
  pipeline::PerturbationOptions perturbation;
  perturbation.rotation_deg = 0.2;
  perturbation.center_shift = 0.05;
  perturbation.point_sigma = 0.02;
  perturbation.line_rotation_deg = 0.5;
  perturbation.line_shift = 0.02;
  pipeline::PerturbReconstruction(perturbation, &model);
  std::printf("scene: %zu images, %zu points, %zu lines (%.1f s to generate)\n", model.images.size(),
              model.points3D.size(), model.lines3D.size(), Seconds(make_start));

  BundleAdjustmentOptions options;
  options.constant_intrinsics = true;
  options.num_threads = threads;
  if (StringFlag(argc, argv, "--solver", "sparse") == "iterative") options.linear_solver = ceres::ITERATIVE_SCHUR;
  OneLineProgress progress(&std::cerr);
  options.callbacks.push_back(&progress);
  const Clock::time_point start = Clock::now();
  BundleAdjuster adjuster(options);
  const colmap::Status status = adjuster.Build(&model);
  if (!status.ok()) {
    std::fprintf(stderr, "%s\n", status.message().c_str());
    return 1;
  }
  const double build_time = Seconds(start);
  progress.set_num_residuals(adjuster.summary().num_residuals);
  const BundleAdjustmentSummary summary = adjuster.Solve();
  progress.Finish();
  const double total = Seconds(start);
  std::printf("%s", summary.Report().c_str());
  std::printf("scale: %d residuals, %s, %d threads: build %.2f s, build+solve %.2f s, peak memory %.2f GiB\n",
              summary.num_residuals, ceres::LinearSolverTypeToString(options.linear_solver), threads, build_time, total, PeakMemoryGiB());
  return summary.ok ? 0 : 1;
}

}  // namespace
}  // namespace plucker

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "colmap") return plucker::RunColmapComparison(argc, argv);
  if (mode == "scale") return plucker::RunScale(argc, argv);
  std::fprintf(stderr, "usage: plucker_ba_bench colmap|scale [--images N] [--points N] [--lines N] [--threads N]\n");
  return 2;
}
