#include "plucker/ceres/bundle_adjustment_summary.h"

#include <cstdio>
#include <sstream>

#include "plucker/base/counted.h"

namespace plucker {

std::string BundleAdjustmentSummary::Report() const {
  std::ostringstream out;
  if (!ok) {
    out << "bundle adjustment: " << message << "\n";
    return out.str();
  }
  out << "bundle adjustment: " << Counted(num_images, "image") << ", " << Counted(num_cameras, "camera") << ", "
      << Counted(num_points, "point") << " (" << num_point_observations << " obs), " << Counted(num_lines, "line")
      << " (" << Counted(num_line_observations, "segment")
      << (num_segment_samples > 0 ? ", " + Counted(num_segment_samples, "interior sample") : std::string()) << "), "
      << Counted(num_residuals, "residual") << ", " << Counted(num_free_parameters, "free parameter") << "\n";
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
                "  cost %.6e -> %.6e; RMS points %.4f -> %.4f px, lines %.4f -> %.4f px\n"
                "  %s, %.3f s (%s, %d threads), %s: %s\n",
                initial_cost, final_cost, initial_rms_point_px, final_rms_point_px, initial_rms_line_px,
                final_rms_line_px, Counted(iterations, "iteration").c_str(), time_seconds, linear_solver.c_str(),
                num_threads, ceres::TerminationTypeToString(termination), termination_reason.c_str());
  out << buffer;
  if (!unobservable_points.empty() || !unobservable_lines.empty()) {
    out << "  not adjusted (seen from fewer than two distinct centres): " << unobservable_points.size() << " points, "
        << unobservable_lines.size() << " lines\n";
  }
  // Only what the user must act on: a freed intrinsic the data do not determine, or why that is unknown.
  if (!intrinsics.not_analysed.empty())
    out << "  intrinsics' constraint not analysed: " << intrinsics.not_analysed << "\n";
  for (const std::string& line : intrinsics.PoorlyConstrainedLines()) out << "  poorly constrained: " << line << "\n";
  return out.str();
}

void SetSolveResult(const ceres::Solver::Summary& ceres_summary, int num_threads, BundleAdjustmentSummary* summary) {
  summary->initial_cost = ceres_summary.initial_cost;
  summary->final_cost = ceres_summary.final_cost;
  summary->iterations = static_cast<int>(ceres_summary.iterations.size()) - 1;
  summary->time_seconds = ceres_summary.total_time_in_seconds;
  summary->linear_solver = ceres::LinearSolverTypeToString(ceres_summary.linear_solver_type_used);
  summary->num_threads = num_threads;
  summary->ceres_report = ceres_summary.FullReport();
  summary->termination = ceres_summary.termination_type;
  summary->termination_reason = ceres_summary.message;
  summary->ok = ceres_summary.IsSolutionUsable();
  summary->message = ceres_summary.message;
}

}  // namespace plucker
