#include "plucker/sim/line_experiment.h"

#include <cmath>
#include <random>

#include "plucker/metrics/line_metrics.h"
#include "plucker/sim/line_scene.h"
#include "plucker/triangulation/line_triangulators.h"

namespace plucker {

namespace {

struct Accumulator {
  int lines = 0;
  int failures = 0;
  double sum_qr = 0.0;
  double sum_algebraic = 0.0;
  double sum_orth = 0.0;
};

}  // namespace

LineExperimentResult RunLineExperiment(const std::vector<int>& views, const std::vector<double>& sigmas,
                                       const LineExperimentOptions& options) {
  LineExperimentResult result;
  std::vector<LineTriangulator> methods;
  int lina_index = -1;
  int opta_index = -1;
  int lin_index = -1;
  for (size_t m = 0; m < options.methods.size(); ++m) {
    methods.push_back(FindLineTriangulator(options.methods[m]));
    if (options.methods[m] == "lina") lina_index = static_cast<int>(m);
    if (options.methods[m] == "opta") opta_index = static_cast<int>(m);
    if (options.methods[m] == "lin") lin_index = static_cast<int>(m);
  }
  for (int num_views : views) {
    const LineScene scene = MakeTwoPlaneScene(num_views);
    for (double sigma : sigmas) {
      // One seed per configuration: rows are reproducible one by one, whatever else is run.
      std::mt19937_64 rng(options.seed + 1000003ull * num_views + static_cast<uint64_t>(sigma * 1000.0));
      std::vector<Accumulator> acc(methods.size());
      LineExperimentComparison comparison;
      comparison.views = num_views;
      comparison.sigma = sigma;
      std::vector<LineTriangulation> solved(methods.size());
      for (int trial = 0; trial < options.trials; ++trial) {
        for (const Segment3D& segment : scene.segments) {
          const std::vector<LineObservation> observations =
              ObserveSegment(scene, segment, options.points_per_segment, sigma, &rng);
          const double points = static_cast<double>(num_views * options.points_per_segment);
          const PluckerLine truth = segment.Line();
          for (size_t m = 0; m < methods.size(); ++m) {
            solved[m] = methods[m] ? methods[m](observations) : LineTriangulation{};
            if (!solved[m].ok()) {
              ++acc[m].failures;
              continue;
            }
            const double qr = QuasiRiemannianLineDistance(solved[m].line, truth);
            const double orth = OrthogonalLineDistance(solved[m].line, truth);
            ++acc[m].lines;
            acc[m].sum_qr += qr * qr;
            acc[m].sum_orth += orth * orth;
            acc[m].sum_algebraic += std::max(0.0, solved[m].algebraic_cost) / points;
          }
          if (lina_index >= 0 && opta_index >= 0 && solved[lina_index].ok() && solved[opta_index].ok()) {
            const LineTriangulation& lina = solved[lina_index];
            const LineTriangulation& opta = solved[opta_index];
            ++comparison.lines;
            // Absolute slack at rounding level: noise-free costs are ~1e-16 either way.
            if (opta.algebraic_cost <= lina.algebraic_cost + 1e-12) {
              ++comparison.opta_cost_not_above_lina;
            }
            if (QuasiRiemannianLineDistance(opta.line, truth) < QuasiRiemannianLineDistance(lina.line, truth)) {
              ++comparison.opta_qr_below_lina;
            }
          }
          if (lin_index >= 0 && lina_index >= 0 && solved[lin_index].ok() && solved[lina_index].ok()) {
            comparison.max_lin_lina_qr =
                std::max(comparison.max_lin_lina_qr,
                         QuasiRiemannianLineDistance(solved[lin_index].line, solved[lina_index].line));
          }
        }
      }
      for (size_t m = 0; m < methods.size(); ++m) {
        LineExperimentRow row;
        row.views = num_views;
        row.sigma = sigma;
        row.method = options.methods[m];
        row.lines = acc[m].lines;
        row.failures = acc[m].failures;
        const double n = std::max(1, acc[m].lines);
        row.rms_qr = std::sqrt(acc[m].sum_qr / n);
        row.rms_orth = std::sqrt(acc[m].sum_orth / n);
        row.rms_algebraic = std::sqrt(acc[m].sum_algebraic / n);
        result.rows.push_back(row);
      }
      result.comparisons.push_back(comparison);
    }
  }
  return result;
}

}  // namespace plucker
