// A line map against dense ground truth (plugins/evaluation/.../surface_evaluation.h, LIMAP's protocol):
// the simulator's box scene (four sides and a top, 16 m²) as a cloud of N points drawn uniformly on it
// or as a mesh of N triangles (each face a grid), and M lines: half on the faces (0.3–1.2 long, each
// endpoint moved by 3 mm Gaussian noise), half crossing the volume (mostly off the surface). τ = 1, 5,
// 10 mm (the scene in metres; LargeTau: 0.05 … 1 m). One thread, so that the times are the algorithm's:
//   build/bin/plucker_bench --benchmark_filter=Surface
// The cost grows linearly in M, and at fixed M as log N plus the leaves within τ of each line's uncovered
// part (about √N on a sampled surface): docs/line_maps.md has the numbers.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/evaluation/surface_evaluation.h"
#include "plucker/geometry/reference_surface.h"
#include "plucker/sim/simulated_scene.h"

namespace plucker {
namespace {

using Eigen::Vector3d;

// The box's rectangles: o, o + u, o + u + v (pairs of SimulatedSceneSurface's triangles).
struct Rectangle {
  Vector3d o, u, v;
};

std::vector<Rectangle> BoxRectangles() {
  const std::vector<SimulatedTriangle> triangles = SimulatedSceneSurface("box");
  std::vector<Rectangle> rectangles;
  for (size_t k = 0; k + 1 < triangles.size(); k += 2) {
    rectangles.push_back({triangles[k].a, triangles[k].b - triangles[k].a, triangles[k].c - triangles[k].b});
  }
  return rectangles;
}

// A point uniform on the box's surface (faces weighted by area).
Vector3d PointOnBox(const std::vector<Rectangle>& rectangles, std::mt19937_64* rng) {
  std::vector<double> areas;
  for (const Rectangle& r : rectangles) areas.push_back(r.u.cross(r.v).norm());
  std::discrete_distribution<int> face(areas.begin(), areas.end());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Rectangle& r = rectangles[face(*rng)];
  return r.o + unit(*rng) * r.u + unit(*rng) * r.v;
}

const std::vector<Vector3d>& Cloud(int n) {
  static std::map<int, std::vector<Vector3d>> cache;
  auto& points = cache[n];
  if (points.empty()) {
    std::mt19937_64 rng(1);
    const std::vector<Rectangle> rectangles = BoxRectangles();
    points.reserve(n);
    for (int i = 0; i < n; ++i) points.push_back(PointOnBox(rectangles, &rng));
  }
  return points;
}

// Each face a grid of about n / 10 triangles (two per cell).
const ReferenceSurface& Mesh(int n) {
  static std::map<int, std::unique_ptr<ReferenceSurface>> cache;
  auto& mesh = cache[n];
  if (!mesh) {
    std::vector<Vector3d> vertices;
    std::vector<Eigen::Vector3i> triangles;
    const int cells = static_cast<int>(std::sqrt(n / 10.0));
    for (const Rectangle& r : BoxRectangles()) {
      const int base = static_cast<int>(vertices.size());
      for (int i = 0; i <= cells; ++i) {
        for (int j = 0; j <= cells; ++j)
          vertices.push_back(r.o + (double(i) / cells) * r.u + (double(j) / cells) * r.v);
      }
      auto at = [&](int i, int j) { return base + i * (cells + 1) + j; };
      for (int i = 0; i < cells; ++i) {
        for (int j = 0; j < cells; ++j) {
          triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
          triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        }
      }
    }
    mesh = std::make_unique<ReferenceSurface>();
    ReferenceSurface::FromTriangles(std::move(vertices), std::move(triangles), mesh.get());
  }
  return *mesh;
}

const colmap::Reconstruction& Lines(int m) {
  static std::map<int, colmap::Reconstruction> cache;
  colmap::Reconstruction& model = cache[m];
  if (model.lines3D.empty()) {
    std::mt19937_64 rng(2);
    const std::vector<Rectangle> rectangles = BoxRectangles();
    std::normal_distribution<double> noise(0.0, 0.003);
    std::uniform_real_distribution<double> unit(0.0, 1.0), cube(-1.2, 1.2);
    for (int k = 0; k < m; ++k) {
      colmap::Line3D line;
      line.line3D_id = k + 1;
      if (k % 2 == 0) {
        const Rectangle& r = rectangles[k / 2 % rectangles.size()];
        do {
          line.p1 = r.o + unit(rng) * r.u + unit(rng) * r.v;
          line.p2 = r.o + unit(rng) * r.u + unit(rng) * r.v;
        } while ((line.p2 - line.p1).norm() < 0.3 || (line.p2 - line.p1).norm() > 1.2);
        line.p1 += Vector3d(noise(rng), noise(rng), noise(rng));
        line.p2 += Vector3d(noise(rng), noise(rng), noise(rng));
      } else {
        line.p1 = Vector3d(cube(rng), cube(rng), 0.75 + 0.6 * cube(rng));
        line.p2 = line.p1 + 0.8 * Vector3d(cube(rng), cube(rng), cube(rng));
      }
      line.line = PluckerLine::FromPoints(line.p1, line.p2).Normalized();
      model.lines3D[line.line3D_id] = line;
    }
  }
  return model;
}

void Evaluate(benchmark::State& state, const ReferenceSurface& surface, int samples,
              const std::vector<double>& tau = {}) {
  const colmap::Reconstruction& lines = Lines(static_cast<int>(state.range(1)));
  evaluation::SurfaceEvaluationOptions options;
  options.tau = tau;
  options.samples = samples;
  options.num_threads = 1;
  evaluation::SurfaceEvaluation result;
  std::string error;
  for (auto _ : state) {
    if (!evaluation::EvaluateAgainstSurface(lines, surface, options, &result, &error)) {
      state.SkipWithError(error.c_str());
    }
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations() * state.range(1));  // lines per second
  state.counters["recall_tau3"] = result.recall[2];
  state.counters["precision_tau3"] = result.precision[2];
}

void BM_SurfaceCloudBuild(benchmark::State& state) {
  const std::vector<Vector3d>& points = Cloud(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    ReferenceSurface surface = ReferenceSurface::FromPoints(points);
    benchmark::DoNotOptimize(surface);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_SurfaceCloudBuild)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

void BM_SurfaceCloud(benchmark::State& state) {
  static std::map<int, ReferenceSurface> surfaces;
  const int n = static_cast<int>(state.range(0));
  if (!surfaces.count(n)) surfaces[n] = ReferenceSurface::FromPoints(Cloud(n));
  Evaluate(state, surfaces[n], 0);
}
BENCHMARK(BM_SurfaceCloud)
    ->Args({100000, 1000})
    ->Args({100000, 10000})
    ->Args({1000000, 1000})
    ->Args({1000000, 10000})
    ->Unit(benchmark::kMillisecond);

void BM_SurfaceMesh(benchmark::State& state) { Evaluate(state, Mesh(static_cast<int>(state.range(0))), 0); }
BENCHMARK(BM_SurfaceMesh)
    ->Args({100000, 1000})
    ->Args({100000, 10000})
    ->Args({1000000, 1000})
    ->Args({1000000, 10000})
    ->Unit(benchmark::kMillisecond);

// Tanks and Temples' larger thresholds: τ = 0.05, 0.1, 0.5, 1 m against the same cloud.
void BM_SurfaceCloudLargeTau(benchmark::State& state) {
  static std::map<int, ReferenceSurface> surfaces;
  const int n = static_cast<int>(state.range(0));
  if (!surfaces.count(n)) surfaces[n] = ReferenceSurface::FromPoints(Cloud(n));
  Evaluate(state, surfaces[n], 0, {0.05, 0.1, 0.5, 1.0});
}
BENCHMARK(BM_SurfaceCloudLargeTau)->Args({1000000, 10000})->Unit(benchmark::kMillisecond);

// LIMAP's estimate: 1000 midpoints per line and τ, each a nearest-distance test.
void BM_SurfaceCloudSampled(benchmark::State& state) {
  static std::map<int, ReferenceSurface> surfaces;
  const int n = static_cast<int>(state.range(0));
  if (!surfaces.count(n)) surfaces[n] = ReferenceSurface::FromPoints(Cloud(n));
  Evaluate(state, surfaces[n], 1000);
}
BENCHMARK(BM_SurfaceCloudSampled)->Args({1000000, 1000})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace plucker
