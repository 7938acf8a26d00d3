// Line triangulation timings: from the measurements (20 points per view) to the corrected line, the
// normalisation and A included, for N = 2, 6 and 12 views.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>

#include <random>
#include <vector>

#include "plucker/sim/line_scene.h"
#include "plucker/triangulation/line_opta.h"
#include "plucker/triangulation/line_triangulators.h"
#include "plucker/triangulation/smallest_eigenvector.h"

namespace plucker {
namespace {

std::vector<std::vector<LineObservation>> MakeTracks(int views) {
  const LineScene scene = MakeTwoPlaneScene(views);
  std::mt19937_64 rng(7);
  std::vector<std::vector<LineObservation>> tracks;
  for (int repeat = 0; repeat < 8; ++repeat) {
    for (const Segment3D& segment : scene.segments) tracks.push_back(ObserveSegment(scene, segment, 20, 1.0, &rng));
  }
  return tracks;
}

void BM_LineTriangulation(benchmark::State& state, const char* method) {
  const auto tracks = MakeTracks(static_cast<int>(state.range(0)));
  const LineTriangulator triangulate = FindLineTriangulator(method);
  size_t i = 0;
  for (auto _ : state) {
    LineTriangulation result = triangulate(tracks[i++ % tracks.size()]);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(BM_LineTriangulation, lin, "lin")->Arg(2)->Arg(6)->Arg(12);
BENCHMARK_CAPTURE(BM_LineTriangulation, lina, "lina")->Arg(2)->Arg(6)->Arg(12);
BENCHMARK_CAPTURE(BM_LineTriangulation, opta, "opta")->Arg(2)->Arg(6)->Arg(12);
BENCHMARK_CAPTURE(BM_LineTriangulation, opta_enum, "opta-enum")->Arg(6);

}  // namespace
}  // namespace plucker

namespace plucker {
namespace {

// The parts of LINa, to see where the time goes.
void BM_BuildAlgebraicLineProblem(benchmark::State& state) {
  const auto tracks = MakeTracks(static_cast<int>(state.range(0)));
  size_t i = 0;
  AlgebraicLineProblem problem;
  std::string message;
  for (auto _ : state) {
    BuildAlgebraicLineProblem(tracks[i++ % tracks.size()], &problem, &message);
    benchmark::DoNotOptimize(problem);
  }
}
BENCHMARK(BM_BuildAlgebraicLineProblem)->Arg(6);

std::vector<Matrix6d> MakeMatrices() {
  std::vector<Matrix6d> matrices;
  for (const auto& t : MakeTracks(6)) {
    AlgebraicLineProblem problem;
    std::string message;
    BuildAlgebraicLineProblem(t, &problem, &message);
    matrices.push_back(problem.A);
  }
  return matrices;
}

void BM_EigenSolver6(benchmark::State& state) {
  const std::vector<Matrix6d> matrices = MakeMatrices();
  size_t i = 0;
  for (auto _ : state) {
    Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(matrices[i++ % matrices.size()]);
    benchmark::DoNotOptimize(eigen.eigenvectors());
  }
}
BENCHMARK(BM_EigenSolver6);

void BM_InverseIteration6(benchmark::State& state) {
  const std::vector<Matrix6d> matrices = MakeMatrices();
  size_t i = 0;
  for (auto _ : state) {
    Vector6d v = SmallestEigenvector(matrices[i++ % matrices.size()]);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_InverseIteration6);

// OPTa's solve alone (A built): SolveOpta (Newton, certified, the dual solver where it declines) and
// the dual solver on its own (one full eigendecomposition per dual step).
void RunOptaSolve(benchmark::State& state, OptaSolution (*solve)(const Matrix6d&)) {
  const std::vector<Matrix6d> matrices = MakeMatrices();
  size_t i = 0;
  for (auto _ : state) {
    OptaSolution solution = solve(matrices[i++ % matrices.size()]);
    benchmark::DoNotOptimize(solution);
  }
}
void BM_SolveOpta6(benchmark::State& state) { RunOptaSolve(state, SolveOpta); }
void BM_SolveOptaDual6(benchmark::State& state) { RunOptaSolve(state, SolveOptaDual); }
BENCHMARK(BM_SolveOpta6);
BENCHMARK(BM_SolveOptaDual6);

}  // namespace
}  // namespace plucker
