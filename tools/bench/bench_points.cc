// Per-point triangulation time against the number of views M, for the point methods of
// lib/plucker/triangulation/point_triangulators.h. Each benchmark iteration triangulates one point of a
// pool of random tracks (σ = 1 px, 1000×1000 images, cameras 4–8 units from a unit-cube scene), so
// the reported time is per point, including the trifocal tensors and the normalisation.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "../../tests/support/point_test_helpers.h"
#include "plucker/triangulation/point_triangulators.h"

namespace plucker {
namespace {

constexpr int kPoolSize = 256;

const std::vector<std::vector<PointObservation>>& Pool(int m) {
  static std::vector<std::vector<std::vector<PointObservation>>> pools(64);
  if (pools[m].empty()) {
    std::mt19937 rng(1000 + m);
    for (int i = 0; i < kPoolSize; ++i) pools[m].push_back(testing::RandomPointTrack(rng, m, 1.0).views);
  }
  return pools[m];
}

void BM_Point(benchmark::State& state, const char* method) {
  const int m = static_cast<int>(state.range(0));
  const PointTriangulator triangulate = FindPointTriangulator(method);
  const auto& pool = Pool(m);
  size_t i = 0;
  long iterations = 0, failures = 0;
  for (auto _ : state) {
    const PointTriangulation result = triangulate(pool[i]);
    benchmark::DoNotOptimize(result.point);
    iterations += result.iterations;
    failures += result.has_point() ? 0 : 1;
    i = (i + 1) % pool.size();
  }
  state.counters["iters"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["failed"] = benchmark::Counter(static_cast<double>(failures), benchmark::Counter::kAvgIterations);
}

void Views(benchmark::internal::Benchmark* b) {
  for (int m : {2, 3, 4, 5, 6, 8, 10, 12, 15, 20, 25, 31}) b->Arg(m);
}

void DenseViews(benchmark::internal::Benchmark* b) {
  for (int m : {3, 5, 10, 20, 31}) b->Arg(m);
}

BENCHMARK_CAPTURE(BM_Point, PointDlt, "dlt")->Apply(Views);
BENCHMARK_CAPTURE(BM_Point, PointTrifocal, "trifocal")->Apply(Views);
BENCHMARK_CAPTURE(BM_Point, PointMl, "ml")->Apply(Views);
BENCHMARK_CAPTURE(BM_Point, PointTrifocalDense, "trifocal-dense")->Apply(DenseViews);

}  // namespace
}  // namespace plucker
