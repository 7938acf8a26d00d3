// Geometric line association and coverage at scale: 10,000 estimated against 10,000 reference lines
// (target: association under 2 s). The reference is N random segments (length 0.2–2) in a 20-unit
// cube, either in random directions or Manhattan (axis-aligned, the hard case for the angle gate: most
// neighbours are parallel); the estimate is each of them with endpoint noise, in shuffled order. The
// gates are the evaluation's defaults: 15° and 0.2 × the scene scale S (RMS distance of the endpoints
// from their centroid, as for a reference without cameras), τ = S × {0.001, 0.005, 0.01}.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "plucker/evaluation/geometric_line_evaluation.h"
#include "plucker/evaluation/line_association.h"
#include "plucker/evaluation/line_coverage.h"

namespace plucker::evaluation {
namespace {

struct Scene {
  std::vector<MapLine> reference, estimate;
  double scale = 0.0;
};

MapLine Segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return {PluckerLine::FromPoints(a, b).Normalized(), a, b};
}

Scene MakeScene(int n, bool manhattan) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-10.0, 10.0), len(0.2, 2.0);
  std::normal_distribution<double> g(0.0, 1.0), noise(0.0, 0.01);
  Scene scene;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng));
    Eigen::Vector3d d = manhattan ? Eigen::Vector3d::Unit(static_cast<int>(rng() % 3))
                                  : Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    scene.reference.push_back(Segment(a, a + len(rng) * d));
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  for (int i : order) {
    const MapLine& r = scene.reference[i];
    scene.estimate.push_back(Segment(r.p1 + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)),
                                     r.p2 + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))));
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const MapLine& r : scene.reference) centre += r.p1 + r.p2;
  centre /= 2.0 * n;
  double sum_sq = 0.0;
  for (const MapLine& r : scene.reference) sum_sq += (r.p1 - centre).squaredNorm() + (r.p2 - centre).squaredNorm();
  scene.scale = std::sqrt(sum_sq / (2.0 * n));
  return scene;
}

void BM_LineAssociation(benchmark::State& state, bool manhattan) {
  const Scene scene = MakeScene(static_cast<int>(state.range(0)), manhattan);
  LineAssociationOptions options;
  options.max_distance = kDefaultMaxDistanceFraction * scene.scale;
  options.cost_scale = 1.0 / scene.scale;
  LineAssociation association;
  std::string error;
  for (auto _ : state) {
    if (!AssociateLines(scene.reference, scene.estimate, options, &association, &error))
      state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(association);
  }
  state.counters["pairs"] = static_cast<double>(association.pairs.size());
  state.counters["allowed"] = static_cast<double>(association.allowed_pairs);
}
BENCHMARK_CAPTURE(BM_LineAssociation, random, false)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LineAssociation, manhattan, true)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_LineCoverage(benchmark::State& state, bool manhattan) {
  const Scene scene = MakeScene(static_cast<int>(state.range(0)), manhattan);
  std::vector<double> tau;
  for (double f : kDefaultTauFractions) tau.push_back(f * scene.scale);
  LineCoverage coverage;
  std::string error;
  for (auto _ : state) {
    if (!ComputeLineCoverage(scene.reference, scene.estimate, tau, &coverage, &error))
      state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(coverage);
  }
  state.counters["precision_tau2"] = coverage.precision[1];
}
BENCHMARK_CAPTURE(BM_LineCoverage, random, false)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LineCoverage, manhattan, true)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace plucker::evaluation
