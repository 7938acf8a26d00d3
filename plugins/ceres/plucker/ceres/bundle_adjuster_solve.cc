// BundleAdjuster: Solve (the solver options, the solve, Ceres' account), the write-back into the model
// and the raw RMS errors before and after; AdjustBundle. Build: bundle_adjuster.cc.
#include "plucker/ceres/bundle_adjuster.h"

#include <ceres/ordered_groups.h>
#include <ceres/solver.h>
#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "plucker/base/parallel_for.h"

namespace plucker {
namespace {

// Ceres logs through glog. Silent: raises glog's threshold for the scope. Verbose: lets Ceres' per-iteration
// lines through, which it writes at VLOG(1), to stderr. Restores glog's flags after.
class CeresLogScope {
 public:
  explicit CeresLogScope(bool verbose)
      : saved_level_(FLAGS_minloglevel), saved_v_(FLAGS_v), saved_to_stderr_(FLAGS_logtostderr) {
    if (verbose) {
      FLAGS_v = std::max(FLAGS_v, 1);
      FLAGS_logtostderr = true;
    } else {
      FLAGS_minloglevel = google::GLOG_FATAL;
    }
  }
  ~CeresLogScope() {
    FLAGS_minloglevel = saved_level_;
    FLAGS_v = saved_v_;
    FLAGS_logtostderr = saved_to_stderr_;
  }
  CeresLogScope(const CeresLogScope&) = delete;
  CeresLogScope& operator=(const CeresLogScope&) = delete;

 private:
  int saved_level_;
  int saved_v_;
  bool saved_to_stderr_;
};

}  // namespace

// Two raw residuals (no loss) per observation, in `observations`' order: each residual block's cost
// function called on its parameter blocks, in parallel. Problem::Evaluate over a subset of the blocks
// would first build a Ceres program of them, which costs as much as Ceres' own preprocessing (0.1–0.2 s
// for 160,000 observations, twice per Solve: before and after); Problem::EvaluateResidualBlock is not
// safe to call concurrently (Ceres 2.1 resets each parameter block's state and manifold Jacobian in it).
// The cost functions are (Ceres calls them from its threads), and this is the call Ceres makes, on the
// same values: the same residuals to the bit.
void BundleAdjuster::RawResiduals(const std::vector<Observation>& observations, std::vector<double>* residuals) {
  const long n = static_cast<long>(observations.size());
  residuals->assign(2 * n, 0.0);
  const int threads = static_cast<int>(std::min<long>(std::max(1, num_threads_), std::max<long>(1, n / 4096)));
  ParallelForRanges(n, threads, [&](long begin, long end, int) {
    std::vector<double*> parameters;
    for (long i = begin; i < end; ++i) {
      problem_->GetParameterBlocksForResidualBlock(observations[i].id, &parameters);
      problem_->GetCostFunctionForResidualBlock(observations[i].id)
          ->Evaluate(parameters.data(), residuals->data() + 2 * i, nullptr);
    }
  });
}

namespace {

// Each element's error: the Σ of its observations' `error` (of their two raw residuals) over its run
// of observations, divided by `terms` per observation. The observations come element by element
// (AddPointResiduals, AddLineResiduals), so a run is one element's whole track.
template <typename Observations, typename ErrorOf, typename Elements>
void WriteMeanErrors(const Observations& observations, const std::vector<double>& residuals, ErrorOf error,
                     double terms, Elements* elements) {
  for (size_t begin = 0; begin < observations.size();) {
    size_t end = begin;
    double sum = 0.0;
    for (; end < observations.size() && observations[end].element_id == observations[begin].element_id; ++end) {
      sum += error(residuals[2 * end], residuals[2 * end + 1]);
    }
    elements->at(observations[begin].element_id).error = sum / (terms * static_cast<double>(end - begin));
    begin = end;
  }
}

double SumOfSquaredPairs(const std::vector<double>& residuals) {
  double sum = 0.0;
  for (size_t i = 0; i + 1 < residuals.size(); i += 2)
    sum += residuals[i] * residuals[i] + residuals[i + 1] * residuals[i + 1];
  return sum;
}

}  // namespace

void BundleAdjuster::EvaluateRms(bool write, double* rms_point, double* rms_line) {
  colmap::Reconstruction& model = *reconstruction_;
  std::vector<double> residuals;
  RawResiduals(point_observations_, &residuals);
  const double sum_point = SumOfSquaredPairs(residuals);
  // A point's error: the mean distance of its reprojections from its keypoints.
  if (write) {
    WriteMeanErrors(
        point_observations_, residuals, [](double x, double y) { return std::sqrt(x * x + y * y); }, 1.0,
        &model.points3D);
  }
  RawResiduals(line_observations_, &residuals);
  const double sum_line = SumOfSquaredPairs(residuals);
  // A line's: the mean distance of its segments' endpoints from its projections.
  if (write) {
    WriteMeanErrors(
        line_observations_, residuals, [](double a, double b) { return std::abs(a) + std::abs(b); }, 2.0,
        &model.lines3D);
  }
  *rms_point = point_observations_.empty() ? 0.0 : std::sqrt(sum_point / point_observations_.size());
  *rms_line = line_observations_.empty() ? 0.0 : std::sqrt(sum_line / (2.0 * line_observations_.size()));
}

ceres::Solver::Options BundleAdjuster::SolverOptions() const {
  ceres::Solver::Options solver;
  SetLinearSolver(options_.linear_solver.value_or(ChooseLinearSolver(solver_stats_)), &solver);
  solver.num_threads = num_threads_;
  solver.max_num_iterations = options_.max_iterations;
  solver.function_tolerance = options_.function_tolerance;
  solver.gradient_tolerance = options_.gradient_tolerance;
  solver.parameter_tolerance = options_.parameter_tolerance;
  solver.logging_type = options_.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  solver.minimizer_progress_to_stdout = false;
  solver.callbacks = options_.callbacks;
  if (solver.linear_solver_type == ceres::SPARSE_SCHUR || solver.linear_solver_type == ceres::DENSE_SCHUR ||
      solver.linear_solver_type == ceres::ITERATIVE_SCHUR) {
    std::shared_ptr<ceres::ParameterBlockOrdering> ordering = EliminationOrdering();
    if (ordering->NumElements() > 0 && ordering->GroupSize(0) > 0 && ordering->GroupSize(1) > 0) {
      solver.linear_solver_ordering = ordering;
    }
  }
  return solver;
}

// Eliminate points and lines first (group 0); cameras and intrinsics form the reduced system (group 1).
std::shared_ptr<ceres::ParameterBlockOrdering> BundleAdjuster::EliminationOrdering() const {
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (const auto& [id, xyz] : points_) ordering->AddElementToGroup(xyz, 0);
  for (const auto& [id, block] : lines_) ordering->AddElementToGroup(block.x, 0);
  for (const auto& [image_id, pose] : poses_) ordering->AddElementToGroup(pose.pose, 1);
  for (const auto& [id, block] : intrinsics_) ordering->AddElementToGroup(block, 1);
  return ordering;
}

BundleAdjustmentSummary BundleAdjuster::Solve() {
  if (problem_ == nullptr) {
    if (summary_.message.empty()) summary_.message = "Solve() called without a successful Build()";
    summary_.ok = false;
    return summary_;
  }
  num_threads_ = ThreadCount(options_.num_threads);
  EvaluateRms(false, &summary_.initial_rms_point_px, &summary_.initial_rms_line_px);
  const ceres::Solver::Options solver = SolverOptions();
  std::string error;
  if (!solver.IsValid(&error)) {
    summary_.ok = false;
    summary_.message = "invalid solver options (" +
                       std::string(ceres::LinearSolverTypeToString(solver.linear_solver_type)) + "): " + error;
    return summary_;
  }
  ceres::Solver::Summary ceres_summary;
  {
    const CeresLogScope log_scope(options_.verbose);
    ceres::Solve(solver, problem_.get(), &ceres_summary);
  }
  SetSolveResult(ceres_summary, solver.num_threads, &summary_);
  WriteBack();
  EvaluateRms(true, &summary_.final_rms_point_px, &summary_.final_rms_line_px);
  if (summary_.ok && options_.analyse_intrinsics) {
    const auto start = std::chrono::steady_clock::now();
    summary_.intrinsics = AnalyseIntrinsics();
    summary_.intrinsics.time_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return summary_;
}

IntrinsicsConstraintReport BundleAdjuster::AnalyseIntrinsics() const {
  IntrinsicsConstraintProblem in;
  in.problem = problem_.get();
  in.gauge_fixed = !gauge_free_;
  for (const Observation& observation : point_observations_) in.point_residuals.push_back(observation.id);
  for (const Observation& observation : line_observations_) in.line_residuals.push_back(observation.id);
  for (const Observation& observation : sample_observations_) in.line_residuals.push_back(observation.id);
  for (const auto& [image_id, block] : poses_) in.poses.push_back(block.pose);
  for (const auto& [id, block] : intrinsics_) {
    const colmap::Camera& camera = reconstruction_->cameras.at(id);
    const std::vector<int> constant = ConstantIntrinsics(camera.model_id, options_);
    IntrinsicsConstraintProblem::Intrinsics entry{id, block, {}};
    for (int i = 0; i < static_cast<int>(camera.params.size()); ++i) {
      if (!std::binary_search(constant.begin(), constant.end(), i)) entry.free.push_back(i);
    }
    in.intrinsics.push_back(std::move(entry));
  }
  return AnalyseIntrinsicsConstraint(in, *reconstruction_);
}

// Writes the blocks back into the model (Ceres leaves the parameters at the best point found); constant
// blocks are not written, so their values stay bit-exact as read.
void BundleAdjuster::WriteBack() {
  colmap::Reconstruction& model = *reconstruction_;
  for (auto& [image_id, block] : poses_) {
    const double* pose = block.pose;
    colmap::Rigid3d& cam_from_world = model.images.at(image_id).cam_from_world;
    if (problem_->IsParameterBlockConstant(pose)) continue;  // bit-exact as read
    cam_from_world.rotation = Eigen::Quaterniond(pose[0], pose[1], pose[2], pose[3]).normalized();
    cam_from_world.translation = Eigen::Vector3d(pose[4], pose[5], pose[6]);
  }
  // Points are constant only by the options (SetStructureConstant); points_ is in id order, a subset of
  // the model's: one walk instead of a lookup each.
  if (!options_.constant_points) {
    auto point = model.points3D.begin();
    for (const auto& [id, xyz] : points_) {
      while (point != model.points3D.end() && point->first != id) ++point;
      if (point == model.points3D.end()) break;  // not reached: points_ is taken from the model
      point->second.xyz = Eigen::Map<const Eigen::Vector3d>(xyz);
    }
  }
  for (const auto& [id, block] : intrinsics_) {
    if (problem_->IsParameterBlockConstant(block)) continue;
    std::vector<double>& params = model.cameras.at(id).params;
    std::copy(block, block + params.size(), params.begin());
  }
  for (auto& [id, block] : lines_) {
    colmap::Line3D& line = model.lines3D.at(id);
    const PluckerLine refined =
        LineInWorldFrame(PluckerLine(OrthonormalToPluckerVector(block.x)), block.anchor).SignAlignedTo(line.line);
    // Keep the 3D segment: its endpoints moved to the nearest points of the refined line.
    const Eigen::Vector3d foot = refined.PointClosestToOrigin();
    const Eigen::Vector3d u = refined.UnitDirection();
    line.p1 = foot + u.dot(line.p1 - foot) * u;
    line.p2 = foot + u.dot(line.p2 - foot) * u;
    line.line = refined;
  }
}

BundleAdjustmentSummary AdjustBundle(const BundleAdjustmentOptions& options, colmap::Reconstruction* reconstruction) {
  BundleAdjuster adjuster(options);
  const Status status = adjuster.Build(reconstruction);
  if (!status.ok()) return adjuster.summary();
  return adjuster.Solve();
}

}  // namespace plucker
