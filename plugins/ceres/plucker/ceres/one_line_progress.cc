#include "plucker/ceres/one_line_progress.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace plucker {

ceres::CallbackReturnType OneLineProgress::operator()(const ceres::IterationSummary& summary) {
  char buffer[256];
  const double rms = num_residuals_ > 0 ? std::sqrt(2.0 * summary.cost / num_residuals_) : 0.0;
  const double relative = summary.cost > 0.0 ? std::abs(summary.cost_change) / summary.cost : 0.0;
  std::snprintf(buffer, sizeof(buffer),
                "\riter %3d  cost %.6e  rms(all) %.4f px  |dcost|/cost %.1e  tr %.1e  %.1f s   ", summary.iteration,
                summary.cost, rms, relative, summary.trust_region_radius, summary.cumulative_time_in_seconds);
  *out_ << buffer << std::flush;
  written_ = true;
  return ceres::SOLVER_CONTINUE;
}

void OneLineProgress::Finish() {
  if (written_) *out_ << "\n" << std::flush;
  written_ = false;
}

}  // namespace plucker
