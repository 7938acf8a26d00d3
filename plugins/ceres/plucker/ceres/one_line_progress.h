#pragma once

// A console progress display for a Ceres solve (BundleAdjustmentOptions::callbacks): one line of `out`,
// rewritten (with '\r') after every iteration, e.g.
//   iter  12  cost 1.234567e+03  rms(all) 0.9812 px  |dcost|/cost 3.2e-05  tr 1.0e+04  2.3 s
// Conventions: `cost` is Ceres' ½ Σ ρ(|r|²); with `num_residuals` (scalar residuals) it is shown as an
// RMS, √(2·cost / num_residuals), of every residual together (in pixels without a robust loss and with
// line weight 1): not the per-kind RMS (points, lines) of BundleAdjustmentSummary::Report, which Ceres'
// iteration summary cannot give; `tr` is the trust-region radius and
// the time is Ceres' cumulative time. Nothing ends the line until Finish(), which writes the final
// newline (only if something was written).

#include <ceres/iteration_callback.h>

#include <iosfwd>

namespace plucker {

class OneLineProgress : public ceres::IterationCallback {
 public:
  explicit OneLineProgress(std::ostream* out, int num_residuals = 0) : out_(out), num_residuals_(num_residuals) {}
  void set_num_residuals(int num_residuals) { num_residuals_ = num_residuals; }
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override;
  void Finish();

 private:
  std::ostream* out_;
  int num_residuals_;
  bool written_ = false;
};

}  // namespace plucker
