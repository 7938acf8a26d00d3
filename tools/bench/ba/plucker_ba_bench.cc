// Bundle adjustment benchmarks that are too slow for a Google Benchmark loop (one measured run each):
//
//   plucker_ba_bench colmap [--scene dense|sparse] [--images N] [--points N] [--threads N] [--solver S]
//                           [--python PYTHON] [--peers yes|pycolmap|no] [--work DIR] [--plucker_ftol X] [--repeats N]
//     The same points-only problem (same model files, poses and points free, intrinsics fixed, same
//     tolerances, all cores) solved by plucker's bundle adjuster, pycolmap's bundle adjustment
//     (tools/bench/ba/pycolmap_ba.py run by PYTHON, e.g. a venv with pycolmap 4.2) and Debian's
//     `colmap bundle_adjuster` (3.8): wall time to convergence and final cost, every cost evaluated by
//     plucker on the output models. A peer that is missing is skipped with a message.
//   plucker_ba_bench scale [--images 200] [--points 50000] [--lines 10000] [--threads N] [--solver
//   auto|sparse_schur|dense_schur|iterative_schur]
//     A synthetic scene with points and lines (> 1,000,000 residuals): time to convergence and peak memory.
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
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
#include <vector>

#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/ceres/cost_functions.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/simulation/model_perturbation.h"
#include "plucker/simulation/model_simulation.h"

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

// One solver's run: seconds inside the solver and build + solve (wall), ½ Σ |r|² of its result.
struct SolverRun {
  double solver = -1.0;
  double wall = -1.0;
  double cost = -1.0;
  int iterations = -1;
};

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The run of median wall time (the lower middle one for an even count: a real run, not an average).
SolverRun MedianRun(std::vector<SolverRun> runs) {
  std::sort(runs.begin(), runs.end(), [](const SolverRun& a, const SolverRun& b) { return a.wall < b.wall; });
  return runs[(runs.size() - 1) / 2];
}

// Tolerances shared by both solvers (Ceres' defaults; COLMAP's CLI defaults are all 0).
constexpr double kFunctionTolerance = 1e-6;
constexpr double kGradientTolerance = 1e-10;
constexpr double kParameterTolerance = 1e-8;
constexpr int kMaxIterations = 100;

// The two comparison scenes of issue 12: "dense" (60 images, 4,000 points, every point in every view)
// and "sparse" (150 images, 20,000 points, tracks of 4–12 views); --images / --points override.
simulation::SimulationOptions ComparisonScene(int argc, char** argv) {
  simulation::SimulationOptions scene;
  scene.scene = "volume";
  const std::string preset = StringFlag(argc, argv, "--scene", "dense");
  if (preset == "sparse") {
    scene.views = 150;
    scene.points = 20000;
    scene.min_point_track = 4;
    scene.max_point_track = 12;
  } else {
    scene.views = 60;
    scene.points = 4000;
  }
  scene.views = IntFlag(argc, argv, "--images", scene.views);
  scene.points = IntFlag(argc, argv, "--points", scene.points);
  scene.lines = 0;
  scene.camera_model = "SIMPLE_RADIAL";  // COLMAP's default
  scene.noise_px = 0.5;
  scene.seed = 11;
  return scene;
}

// "Time : <s> [s]", "Iterations : <n>" from COLMAP 3.8's log.
void ParseColmapLog(const std::filesystem::path& path, double* time, int* iterations) {
  std::ifstream log(path);
  std::string line;
  while (std::getline(log, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    if (line.find("Time") != std::string::npos) *time = std::atof(line.c_str() + colon + 1);
    if (line.find("Iterations") != std::string::npos) *iterations = std::atoi(line.c_str() + colon + 1);
  }
}

// A number from pycolmap_ba.py's JSON line ("key": value); -1 if absent.
double JsonNumber(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  return at == std::string::npos ? -1.0 : std::atof(json.c_str() + at + key.size() + 3);
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int RunColmapComparison(int argc, char** argv) {
  const simulation::SimulationOptions scene = ComparisonScene(argc, argv);
  const int threads = IntFlag(argc, argv, "--threads", static_cast<int>(std::thread::hardware_concurrency()));
  const std::filesystem::path work = StringFlag(argc, argv, "--work", "/tmp/plucker_ba_bench_colmap");
  // The interpreter that has pycolmap (a benchmark-only venv); the script is found beside this source.
  const std::string python = StringFlag(argc, argv, "--python", "python3");
  const std::string script =
      StringFlag(argc, argv, "--pycolmap-script", PLUCKER_SOURCE_DIR "/tools/bench/ba/pycolmap_ba.py");
  std::filesystem::remove_all(work);
  for (const char* dir : {"input", "colmap", "pycolmap"}) std::filesystem::create_directories(work / dir);

  colmap::Reconstruction truth;
  std::string error;
  if (!simulation::SimulateNoisyScene(scene, &truth, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  colmap::Reconstruction start = truth;
  simulation::PerturbationOptions perturbation;
  perturbation.rotation_deg = 0.2;
  perturbation.center_shift = 0.05;
  perturbation.point_sigma = 0.02;
  simulation::PerturbReconstruction(perturbation, &start);
  Status status = colmap::WriteModel((work / "input").string(), start, colmap::ModelFormat::kBinary);
  if (!status.ok()) {
    std::fprintf(stderr, "%s\n", status.message().c_str());
    return 1;
  }
  // Every solver starts from the same files.
  colmap::Reconstruction ours;
  status = colmap::ReadModel((work / "input").string(), &ours);
  if (!status.ok()) {
    std::fprintf(stderr, "%s\n", status.message().c_str());
    return 1;
  }
  int num_observations = 0;
  for (const auto& [id, point] : ours.points3D) num_observations += static_cast<int>(point.track.size());
  std::printf(
      "problem: %zu images, %zu points, %d observations (%d residuals), SIMPLE_RADIAL, intrinsics fixed, %d threads\n",
      ours.images.size(), ours.points3D.size(), num_observations, 2 * num_observations, threads);
  std::printf("initial cost (plucker's evaluation): %.6e\n", PointCost(ours));

  // COLMAP 3.8.
  double colmap_solver_time = -1.0, colmap_wall = -1.0, colmap_cost = -1.0;
  int colmap_iterations = -1;
  // --peers yes (both), pycolmap (not COLMAP: its runs take the longest) or no.
  const std::string peers_flag = StringFlag(argc, argv, "--peers", "yes");
  const bool peers = peers_flag != "no";
  if (peers && peers_flag != "pycolmap" && HaveColmap()) {
    std::ostringstream command;
    command << "colmap bundle_adjuster --input_path " << (work / "input") << " --output_path " << (work / "colmap")
            << " --BundleAdjustment.max_num_iterations " << kMaxIterations << " --BundleAdjustment.function_tolerance "
            << kFunctionTolerance << " --BundleAdjustment.gradient_tolerance " << kGradientTolerance
            << " --BundleAdjustment.parameter_tolerance " << kParameterTolerance
            << " --BundleAdjustment.refine_focal_length 0 --BundleAdjustment.refine_principal_point 0"
            << " --BundleAdjustment.refine_extra_params 0 --BundleAdjustment.refine_extrinsics 1 > "
            << (work / "colmap.log") << " 2>&1";
    const Clock::time_point colmap_start = Clock::now();
    const int colmap_status = std::system(command.str().c_str());
    colmap_wall = Seconds(colmap_start);
    if (colmap_status != 0) {
      std::fprintf(stderr, "colmap failed (%d); see %s\n", colmap_status, (work / "colmap.log").c_str());
      return 1;
    }
    ParseColmapLog(work / "colmap.log", &colmap_solver_time, &colmap_iterations);
    colmap::Reconstruction colmap_result;
    status = colmap::ReadModel((work / "colmap").string(), &colmap_result);
    if (!status.ok()) {
      std::fprintf(stderr, "%s\n", status.message().c_str());
      return 1;
    }
    colmap_cost = PointCost(colmap_result);
  } else {
    std::printf("COLMAP 3.8: SKIPPED (%s)\n", !peers ? "--peers no"
                                              : peers_flag == "pycolmap"
                                                  ? "--peers pycolmap"
                                                  : "`colmap` is not on PATH; Debian package colmap");
  }

  // plucker's options; its run and pycolmap's, each from the same input files.
  BundleAdjustmentOptions options;
  options.constant_intrinsics = true;
  options.num_threads = threads;
  const std::string solver = StringFlag(argc, argv, "--solver", "auto");
  if (!ParseLinearSolver(solver, &options.linear_solver)) {
    std::fprintf(stderr, "unknown --solver %s\n", solver.c_str());
    return 2;
  }
  // --plucker_ftol: a tighter function tolerance for plucker only (to see what reaching COLMAP's last
  // digits costs); the default is the shared tolerance.
  const std::string ftol = StringFlag(argc, argv, "--plucker_ftol", "");
  options.function_tolerance = ftol.empty() ? kFunctionTolerance : std::atof(ftol.c_str());
  options.gradient_tolerance = kGradientTolerance;
  options.parameter_tolerance = kParameterTolerance;
  options.max_iterations = kMaxIterations;
  const bool verbose = StringFlag(argc, argv, "--verbose", "no") == "yes";
  const colmap::Reconstruction input = ours;

  auto run_plucker = [&](SolverRun* run, std::string* name) {
    colmap::Reconstruction model = input;
    // Build + solve, as pycolmap_ba.py times pycolmap (the adjuster's teardown is outside both).
    auto adjuster = std::make_unique<BundleAdjuster>(options);
    const Clock::time_point solve_start = Clock::now();
    BundleAdjustmentSummary summary = adjuster->Build(&model).ok() ? adjuster->Solve() : adjuster->summary();
    run->wall = Seconds(solve_start);
    adjuster.reset();
    if (!summary.ok) {
      std::fprintf(stderr, "%s\n", summary.message.c_str());
      return false;
    }
    if (verbose) std::printf("%s\n", summary.ceres_report.c_str());
    run->solver = summary.time_seconds;
    run->iterations = summary.iterations;
    run->cost = PointCost(model);
    *name = std::string("plucker (") + summary.linear_solver + ")";
    return true;
  };
  // False (with a message) when pycolmap is not there; exits on a failure of a run that started.
  bool have_pycolmap = peers;
  auto run_pycolmap = [&](SolverRun* run) {
    std::ostringstream command;
    command << python << " " << script << " " << (work / "input") << " " << (work / "pycolmap") << " --threads "
            << threads << " --function-tolerance " << kFunctionTolerance << " --gradient-tolerance "
            << kGradientTolerance << " --parameter-tolerance " << kParameterTolerance << " --max-iterations "
            << kMaxIterations << " > " << (work / "pycolmap.json") << " 2> " << (work / "pycolmap.log");
    const int rc = std::system(command.str().c_str());
    const std::string json = ReadFile(work / "pycolmap.json");
    if (rc != 0 || json.rfind("SKIPPED", 0) == 0 || json.empty()) {
      std::printf("pycolmap: SKIPPED (%s)\n", rc != 0        ? ("see " + (work / "pycolmap.log").string()).c_str()
                                              : json.empty() ? "no output"
                                                             : json.substr(0, json.find('\n')).c_str());
      have_pycolmap = false;
      return true;
    }
    run->wall = JsonNumber(json, "wall_s");
    run->solver = JsonNumber(json, "total_time_in_seconds");
    run->iterations = static_cast<int>(JsonNumber(json, "num_iterations"));
    colmap::Reconstruction result;
    const Status read = colmap::ReadModel((work / "pycolmap").string(), &result);
    if (!read.ok()) {
      std::fprintf(stderr, "%s\n", read.message().c_str());
      return false;
    }
    run->cost = PointCost(result);
    return true;
  };

  // --repeats N: N runs of each, alternating which goes first (the machine's speed drifts), the ratio
  // of each pair and their median and range.
  const int repeats = std::max(1, IntFlag(argc, argv, "--repeats", 1));
  std::vector<SolverRun> plucker_runs, pycolmap_runs;
  std::vector<double> ratios;
  std::string ours_name;
  for (int r = 0; r < repeats; ++r) {
    SolverRun mine, theirs;
    const bool pycolmap_first = r % 2 == 1;
    if (pycolmap_first && have_pycolmap && !run_pycolmap(&theirs)) return 1;
    if (!run_plucker(&mine, &ours_name)) return 1;
    if (!pycolmap_first && have_pycolmap && !run_pycolmap(&theirs)) return 1;
    plucker_runs.push_back(mine);
    if (have_pycolmap) {
      pycolmap_runs.push_back(theirs);
      ratios.push_back(mine.wall / theirs.wall);
    }
  }
  const SolverRun ours_run = MedianRun(plucker_runs);
  std::printf("%-34s %10s %12s %12s %16s %10s %14s\n", "solver", "iterations", "solver s", "wall s", "final cost",
              "wall ratio", "cost rel. diff");
  auto row = [&](const std::string& name, const SolverRun& run) {
    if (run.wall < 0.0) return;
    std::printf("%-34s %10d %12.3f %12.3f %16.9e %10.3f %14.2e\n", name.c_str(), run.iterations, run.solver, run.wall,
                run.cost, ours_run.wall / run.wall, (ours_run.cost - run.cost) / run.cost);
  };
  row(ours_name, ours_run);
  if (have_pycolmap) row("pycolmap 4.2 (build+solve)", MedianRun(pycolmap_runs));
  row("COLMAP 3.8 bundle_adjuster (proc)", SolverRun{colmap_solver_time, colmap_wall, colmap_cost, colmap_iterations});
  std::printf(
      "(wall ratio = plucker's build+solve wall / the row's; cost rel. diff = (plucker - row) / row; COLMAP's "
      "wall includes its process start and model I/O, its solver time does not; with --repeats, the median "
      "run of each)\n");
  if (repeats > 1 && !ratios.empty()) {
    std::printf("plucker / pycolmap wall, %d alternated pairs:", repeats);
    for (double ratio : ratios) std::printf(" %.3f", ratio);
    std::sort(ratios.begin(), ratios.end());
    std::printf("; median %.3f, range %.3f–%.3f\n", Median(ratios), ratios.front(), ratios.back());
  }
  return 0;
}

int RunScale(int argc, char** argv) {
  simulation::SimulationOptions scene;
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
  if (!simulation::SimulateNoisyScene(scene, &truth, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  colmap::Reconstruction model = truth;
  simulation::PerturbationOptions perturbation;
  perturbation.rotation_deg = 0.2;
  perturbation.center_shift = 0.05;
  perturbation.point_sigma = 0.02;
  perturbation.line_rotation_deg = 0.5;
  perturbation.line_shift = 0.02;
  simulation::PerturbReconstruction(perturbation, &model);
  std::printf("scene: %zu images, %zu points, %zu lines (%.1f s to generate)\n", model.images.size(),
              model.points3D.size(), model.lines3D.size(), Seconds(make_start));

  BundleAdjustmentOptions options;
  options.constant_intrinsics = true;
  options.num_threads = threads;
  if (!ParseLinearSolver(StringFlag(argc, argv, "--solver", "auto"), &options.linear_solver)) {
    std::fprintf(stderr, "--solver must be auto, sparse_schur, dense_schur or iterative_schur\n");
    return 2;
  }
  OneLineProgress progress(&std::cerr);
  options.callbacks.push_back(&progress);
  const Clock::time_point start = Clock::now();
  BundleAdjuster adjuster(options);
  const Status status = adjuster.Build(&model);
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
              summary.num_residuals, summary.linear_solver.c_str(), threads, build_time, total, PeakMemoryGiB());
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
