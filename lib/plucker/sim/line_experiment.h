#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace plucker {

// The simulated experiment of Wu et al. (2015), Section 6, on the scene of line_scene.h: for each
// configuration (views, σ) and each method, `trials` independent noise draws of every segment.
struct LineExperimentOptions {
  std::vector<std::string> methods = {"lin", "lina", "opta"};
  int points_per_segment = 20;
  int trials = 150;
  uint64_t seed = 2015;
};

struct LineExperimentRow {
  int views = 0;
  double sigma = 0.0;
  std::string method;
  int lines = 0;               // successful triangulations
  int failures = 0;            // non-ok statuses
  double rms_qr = 0.0;         // RMS quasi-Riemannian distance to the true line
  double rms_algebraic = 0.0;  // RMS algebraic point-line distance: sqrt(mean over lines of LᵀAL / points)
  double rms_orth = 0.0;       // RMS orthogonal distance to the true line
};

// Per-configuration comparison of OPTa against LINa on identical noise (only when both were run).
struct LineExperimentComparison {
  int views = 0;
  double sigma = 0.0;
  int lines = 0;
  int opta_cost_not_above_lina = 0;  // LᵀAL(OPTa) ≤ LᵀAL(LINa) + 1e-12
  int opta_qr_below_lina = 0;        // d_QR(OPTa) < d_QR(LINa)
  double max_lin_lina_qr = 0.0;      // largest d_QR between LIN and LINa (Lemma 1: zero)
};

struct LineExperimentResult {
  std::vector<LineExperimentRow> rows;
  std::vector<LineExperimentComparison> comparisons;
};

// Runs every (views, σ) pair in the cross product of the two lists.
LineExperimentResult RunLineExperiment(const std::vector<int>& views, const std::vector<double>& sigmas,
                                       const LineExperimentOptions& options);

}  // namespace plucker
