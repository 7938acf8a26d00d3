#include "plucker/ceres/bundle_adjuster.h"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/ordered_groups.h>
#include <ceres/product_manifold.h>
#include <ceres/solver.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <set>
#include <sstream>

#include "plucker/base/parallel_for.h"
#include "plucker/ceres/line_reprojection_cost.h"
#include "plucker/ceres/point_reprojection_cost.h"

#include "plucker/colmap/scene/camera_checks.h"

namespace plucker {
namespace {


bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

std::string Str(const Eigen::Vector2d& v) {
  std::ostringstream out;
  out << "(" << v.x() << ", " << v.y() << ")";
  return out.str();
}

// NaN/Inf anywhere the problem would read. The message names the element.
Status CheckFinite(const colmap::Reconstruction& model) {
  for (const auto& [id, camera] : model.cameras) {
    if (!camera.HasValidParams()) {
      return Status::Error("camera " + std::to_string(id) + ": unknown model or wrong number of parameters");
    }
    if (!AllFinite(camera.params)) return Status::Error("camera " + std::to_string(id) + ": non-finite parameter");
    const Status usable = colmap::CheckCameraIntrinsics(camera);
    if (!usable.ok()) return usable;
  }
  for (const auto& [id, image] : model.images) {
    const colmap::Rigid3d& pose = image.cam_from_world;
    if (!pose.rotation.coeffs().allFinite() || !pose.translation.allFinite()) {
      return Status::Error("image " + std::to_string(id) + ": non-finite cam_from_world");
    }
    if (pose.HasZeroRotation()) return Status::Error("image " + std::to_string(id) + ": zero quaternion");
    if (model.cameras.count(image.camera_id) == 0) {
      return Status::Error("image " + std::to_string(id) + ": camera " + std::to_string(image.camera_id) +
                           " does not exist");
    }
  }
  for (const auto& [id, point] : model.points3D) {
    if (!point.xyz.allFinite()) return Status::Error("point3D " + std::to_string(id) + ": non-finite xyz");
    for (const colmap::TrackElement& element : point.track) {
      const auto image = model.images.find(element.image_id);
      if (image == model.images.end() || element.point2D_idx >= image->second.points2D.size()) {
        return Status::Error("point3D " + std::to_string(id) + ": track refers to a missing image or keypoint");
      }
      const Eigen::Vector2d& xy = image->second.points2D[element.point2D_idx].xy;
      if (!xy.allFinite()) {
        return Status::Error("image " + std::to_string(element.image_id) + " keypoint " +
                             std::to_string(element.point2D_idx) + " (point3D " + std::to_string(id) +
                             "): non-finite observation " + Str(xy));
      }
    }
  }
  for (const auto& [id, line] : model.lines3D) {
    if (!line.line.coords().allFinite() || !(line.line.direction().norm() > 0.0)) {
      return Status::Error("line3D " + std::to_string(id) + ": non-finite Plücker coordinates or zero direction");
    }
    for (const colmap::LineTrackElement& element : line.track) {
      const auto segment = model.segments2D.find({element.image_id, element.segment_id});
      if (segment == model.segments2D.end() || model.images.count(element.image_id) == 0) {
        return Status::Error("line3D " + std::to_string(id) + ": track refers to a missing image or segment");
      }
      if (!segment->second.p1.allFinite() || !segment->second.p2.allFinite()) {
        return Status::Error("image " + std::to_string(element.image_id) + " segment " +
                             std::to_string(element.segment_id) + " (line3D " + std::to_string(id) +
                             "): non-finite endpoint");
      }
    }
  }
  return Status::Ok();
}

// True if the centres include two that are distinct (relative to the scene scale).
bool HasTwoDistinctCenters(const std::vector<Eigen::Vector3d>& centers, double scale) {
  for (size_t i = 1; i < centers.size(); ++i) {
    if ((centers[i] - centers[0]).norm() > 1e-9 * scale) return true;
  }
  return false;
}

const char* LinearSolverName(ceres::LinearSolverType type) { return ceres::LinearSolverTypeToString(type); }

// Raises glog's threshold for the scope (Ceres logs through glog), unless verbose; restores it after.
class CeresLogScope {
 public:
  explicit CeresLogScope(bool verbose) : saved_(FLAGS_minloglevel) {
    if (!verbose) FLAGS_minloglevel = google::GLOG_FATAL;
  }
  ~CeresLogScope() { FLAGS_minloglevel = saved_; }
  CeresLogScope(const CeresLogScope&) = delete;
  CeresLogScope& operator=(const CeresLogScope&) = delete;

 private:
  int saved_;
};

// The parameter indices of a camera model that stay constant under the options (focal lengths first,
// then the principal point, then the extra parameters).
std::vector<int> ConstantIntrinsics(int model_id, const BundleAdjustmentOptions& options) {
  const int num_params = colmap::CameraModelNumParams(model_id);
  const int num_focal = colmap::CameraModelNumFocalParams(model_id);
  std::vector<int> constant;
  for (int i = 0; i < num_params; ++i) {
    const bool refined = options.constant_intrinsics ? false
                         : i < num_focal              ? options.refine_focal_length
                         : i < num_focal + 2          ? options.refine_principal_point
                                                      : options.refine_extra_params;
    if (!refined) constant.push_back(i);
  }
  return constant;
}

using PoseManifold = ceres::ProductManifold<ceres::QuaternionManifold, ceres::EuclideanManifold<3>>;

// The gauge image's pose: PoseManifold with one translation coordinate held, as a tangent space of 6
// whose `held` direction does nothing (its PlusJacobian column is zero). Why not
// ProductManifold<QuaternionManifold, SubsetManifold> (tangent 5): one 5-wide block among 6-wide ones
// makes Ceres fall back from its fixed-size Schur kernels (<2, 3, 6>) to dynamic ones, which measured
// ~1.5× slower. The solution is the same: the held direction has zero Jacobian and zero gradient, and
// Levenberg–Marquardt's diagonal damping keeps the normal equations positive definite, so its step is 0
// and the other steps are those of the reduced problem. It is not a Ceres manifold in the strict sense
// (Minus∘Plus drops the held component), which nothing in the solve relies on.
class GaugePoseManifold final : public ceres::Manifold {
 public:
  explicit GaugePoseManifold(int held) : held_(3 + held) {}
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override {
    double d[6];
    std::copy(delta, delta + 6, d);
    d[held_] = 0.0;
    return pose_.Plus(x, d, x_plus_delta);
  }
  bool PlusJacobian(const double* x, double* jacobian) const override {
    if (!pose_.PlusJacobian(x, jacobian)) return false;
    for (int row = 0; row < 7; ++row) jacobian[row * 6 + held_] = 0.0;
    return true;
  }
  bool Minus(const double* y, const double* x, double* y_minus_x) const override {
    if (!pose_.Minus(y, x, y_minus_x)) return false;
    y_minus_x[held_] = 0.0;
    return true;
  }
  bool MinusJacobian(const double* x, double* jacobian) const override {
    if (!pose_.MinusJacobian(x, jacobian)) return false;
    for (int col = 0; col < 7; ++col) jacobian[held_ * 7 + col] = 0.0;
    return true;
  }

 private:
  int held_;  // tangent index
  PoseManifold pose_;
};

}  // namespace

bool HoldsAllIntrinsics(const BundleAdjustmentOptions& options) {
  return options.constant_intrinsics ||
         !(options.refine_focal_length || options.refine_principal_point || options.refine_extra_params);
}

bool ParseLinearSolver(const std::string& name, std::optional<ceres::LinearSolverType>* solver) {
  if (name == "auto") solver->reset();
  else if (name == "sparse_schur") *solver = ceres::SPARSE_SCHUR;
  else if (name == "dense_schur") *solver = ceres::DENSE_SCHUR;
  else if (name == "iterative_schur") *solver = ceres::ITERATIVE_SCHUR;
  else return false;
  return true;
}

ceres::LinearSolverType ChooseLinearSolver(const LinearSolverStats& stats) {
  const double mean_track = stats.observations > 0.0 ? stats.squared_tracks / stats.observations : 0.0;
  if (stats.free_camera_blocks > kIterativeCameraBlocks || mean_track > kIterativeMeanTrack) return ceres::ITERATIVE_SCHUR;
  if (stats.free_camera_blocks <= kDenseCameraBlocks) return ceres::DENSE_SCHUR;
  return ceres::SPARSE_SCHUR;
}

bool ParseRobustLoss(const std::string& name, RobustLoss* loss) {
  if (name == "none") *loss = RobustLoss::kNone;
  else if (name == "huber") *loss = RobustLoss::kHuber;
  else if (name == "cauchy") *loss = RobustLoss::kCauchy;
  else return false;
  return true;
}

std::string BundleAdjustmentSummary::Report() const {
  std::ostringstream out;
  if (!ok) {
    out << "bundle adjustment: " << message << "\n";
    return out.str();
  }
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
                "bundle adjustment: %d images, %d cameras, %d points (%d obs), %d lines (%d segments), %d residuals, "
                "%d free parameters\n"
                "  cost %.6e -> %.6e; RMS points %.4f -> %.4f px, lines %.4f -> %.4f px\n"
                "  %d iterations, %.3f s (%s, %d threads), %s: %s\n",
                num_images, num_cameras, num_points, num_point_observations, num_lines, num_line_observations,
                num_residuals, num_free_parameters, initial_cost, final_cost, initial_rms_point_px,
                final_rms_point_px, initial_rms_line_px, final_rms_line_px, iterations, time_seconds,
                linear_solver.c_str(), num_threads, ceres::TerminationTypeToString(termination), termination_reason.c_str());
  out << buffer;
  if (!unobservable_points.empty() || !unobservable_lines.empty()) {
    out << "  not adjusted (seen from fewer than two distinct centres): " << unobservable_points.size()
        << " points, " << unobservable_lines.size() << " lines\n";
  }
  return out.str();
}

BundleAdjuster::BundleAdjuster(BundleAdjustmentOptions options) : options_(std::move(options)) {}
BundleAdjuster::~BundleAdjuster() = default;

Status BundleAdjuster::Build(colmap::Reconstruction* reconstruction) {
  summary_ = BundleAdjustmentSummary();
  problem_.reset();
  poses_.clear();
  lines_.clear();
  points_.clear();
  intrinsics_.clear();
  parameters_.clear();
  point_observations_.clear();
  line_observations_.clear();
  Status status = CheckFinite(*reconstruction);
  if (!status.ok()) {
    summary_.message = "refusing to adjust: " + status.message();
    return Status::Error(summary_.message);
  }
  if (!(options_.loss_scale_px > 0.0) || !std::isfinite(options_.loss_scale_px)) {
    summary_.message = "refusing to adjust: the robust loss scale must be a positive number of pixels";
    return Status::Error(summary_.message);
  }
  reconstruction_ = reconstruction;
  colmap::Reconstruction& model = *reconstruction;

  // Scene scale: RMS distance of the camera centres from their centroid.
  std::map<colmap::image_t, Eigen::Vector3d> centers;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& [id, image] : model.images) {
    centers[id] = image.ProjectionCenter();
    centroid += centers[id];
  }
  if (!centers.empty()) centroid /= static_cast<double>(centers.size());
  double scale = 0.0;
  for (const auto& [id, center] : centers) scale += (center - centroid).squaredNorm();
  scale = centers.size() > 1 ? std::sqrt(scale / centers.size()) : 1.0;
  if (!(scale > 0.0)) scale = 1.0;

  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_ = std::make_unique<ceres::Problem>(problem_options);
  ceres::Problem& problem = *problem_;

  ceres::LossFunction* point_loss = nullptr;
  ceres::LossFunction* line_loss = nullptr;
  switch (options_.loss) {
    case RobustLoss::kNone: break;
    case RobustLoss::kHuber:
      point_loss = new ceres::HuberLoss(options_.loss_scale_px);
      line_loss = new ceres::HuberLoss(options_.loss_scale_px);
      break;
    case RobustLoss::kCauchy:
      point_loss = new ceres::CauchyLoss(options_.loss_scale_px);
      line_loss = new ceres::CauchyLoss(options_.loss_scale_px);
      break;
  }

  // With constant intrinsics the cost functions hold them (no intrinsics block; see the header).
  const bool intrinsics_in_costs = HoldsAllIntrinsics(options_);
  solver_stats_ = LinearSolverStats();

  // The observable points and lines (seen from two distinct centres), the images and cameras they use.
  std::vector<colmap::point3D_t> point_ids;
  std::vector<colmap::line3D_t> line_ids;
  std::set<colmap::image_t> used_images;
  std::set<colmap::camera_t> used_cameras;
  std::vector<Eigen::Vector3d> track_centers;
  for (const auto& [id, point] : model.points3D) {
    track_centers.clear();
    for (const colmap::TrackElement& element : point.track) track_centers.push_back(centers.at(element.image_id));
    if (!HasTwoDistinctCenters(track_centers, scale)) {
      summary_.unobservable_points.push_back(id);
      continue;
    }
    point_ids.push_back(id);
    for (const colmap::TrackElement& element : point.track) used_images.insert(element.image_id);
  }
  for (const auto& [id, line] : model.lines3D) {
    track_centers.clear();
    for (const colmap::LineTrackElement& element : line.track) track_centers.push_back(centers.at(element.image_id));
    if (!HasTwoDistinctCenters(track_centers, scale)) {
      summary_.unobservable_lines.push_back(id);
      continue;
    }
    line_ids.push_back(id);
    for (const colmap::LineTrackElement& element : line.track) used_images.insert(element.image_id);
  }
  for (const colmap::image_t image_id : used_images) used_cameras.insert(model.images.at(image_id).camera_id);

  // Every parameter block lives in one buffer, in a fixed order: points, lines, poses, intrinsics, each
  // by id. Ceres orders the blocks of an elimination group by address (ParameterBlockOrdering holds
  // std::set<double*>), and that order sets the rounding of the Schur complement: with the blocks in
  // the model's own allocations the last bits of a solve depended on where the heap put them (two
  // processes reading the same model could differ by 1e-17). Here the addresses follow the ids.
  size_t size = 3 * point_ids.size() + kOrthonormalLineAmbientSize * line_ids.size() + 7 * used_images.size();
  if (!intrinsics_in_costs) {
    for (const colmap::camera_t id : used_cameras) size += model.cameras.at(id).params.size();
  }
  parameters_.assign(size, 0.0);
  double* next = parameters_.data();
  auto take = [&next](size_t n) {
    double* block = next;
    next += n;
    return block;
  };
  for (const colmap::point3D_t id : point_ids) {
    double* xyz = take(3);
    const Eigen::Vector3d& value = model.points3D.at(id).xyz;
    std::copy(value.data(), value.data() + 3, xyz);
    points_.emplace_back(id, xyz);
  }
  for (const colmap::line3D_t id : line_ids) {
    LineBlock& block = lines_[id];
    block.x = take(kOrthonormalLineAmbientSize);
    const PluckerLine world_line = model.lines3D.at(id).line.Normalized();
    block.anchor = MakeLineAnchor(world_line, scale);
    if (!PluckerToOrthonormal(LineInAnchorFrame(world_line, block.anchor).coords(), block.x)) {
      summary_.message = "refusing to adjust: line3D " + std::to_string(id) + " is not a valid line";
      problem_.reset();
      return Status::Error(summary_.message);
    }
  }
  for (const colmap::image_t image_id : used_images) {
    double* pose = take(7);
    const colmap::Rigid3d& cam_from_world = model.images.at(image_id).cam_from_world;
    const Eigen::Quaterniond q = cam_from_world.UnitRotation();  // safe for any finite non-zero quaternion
    const Eigen::Vector3d& t = cam_from_world.translation;
    const double values[7] = {q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z()};
    std::copy(values, values + 7, pose);
    poses_[image_id].pose = pose;
  }
  if (!intrinsics_in_costs) {
    for (const colmap::camera_t id : used_cameras) {
      const std::vector<double>& params = model.cameras.at(id).params;
      double* block = take(params.size());
      std::copy(params.begin(), params.end(), block);
      intrinsics_[id] = block;
    }
  }

  // Points.
  for (const auto& [id, xyz] : points_) {
    const colmap::Point3D& point = model.points3D.at(id);
    for (const colmap::TrackElement& element : point.track) {
      const colmap::Image& image = model.images.at(element.image_id);
      const colmap::Camera& camera = model.cameras.at(image.camera_id);
      double* pose = poses_.at(element.image_id).pose;
      const Eigen::Vector2d& observed = image.points2D[element.point2D_idx].xy;
      const ceres::ResidualBlockId block =
          intrinsics_in_costs
              ? problem.AddResidualBlock(
                    CreateAnalyticPointReprojectionCost(camera.model_id, observed, camera.params.data()), point_loss,
                    pose, xyz)
              : problem.AddResidualBlock(CreateAnalyticPointReprojectionCost(camera.model_id, observed), point_loss,
                                         pose, xyz, intrinsics_.at(image.camera_id));
      point_observations_.push_back({block, id});
    }
    ++summary_.num_points;
    solver_stats_.observations += static_cast<double>(point.track.size());
    solver_stats_.squared_tracks += static_cast<double>(point.track.size()) * static_cast<double>(point.track.size());
  }

  // Lines.
  double mean_length = 0.0;
  int num_segments = 0;
  for (const auto& [id, line] : model.lines3D) {
    for (const colmap::LineTrackElement& element : line.track) {
      const colmap::LineSegment2D& segment = model.segments2D.at({element.image_id, element.segment_id});
      mean_length += (segment.p2 - segment.p1).norm();
      ++num_segments;
    }
  }
  if (num_segments > 0) mean_length /= num_segments;
  for (auto& [id, block] : lines_) {
    const colmap::Line3D& line = model.lines3D.at(id);
    problem.AddParameterBlock(block.x, kOrthonormalLineAmbientSize, new OrthonormalLineManifold);
    for (const colmap::LineTrackElement& element : line.track) {
      const colmap::LineSegment2D& segment = model.segments2D.at({element.image_id, element.segment_id});
      const colmap::Image& image = model.images.at(element.image_id);
      const colmap::Camera& camera = model.cameras.at(image.camera_id);
      double* pose = poses_.at(element.image_id).pose;
      const double weight = options_.weight_lines_by_length && mean_length > 0.0
                                ? std::sqrt((segment.p2 - segment.p1).norm() / mean_length)
                                : 1.0;
      ceres::CostFunction* cost =
          CreateAnalyticLineReprojectionCost(camera.model_id, PoseLayout::kPose, segment.p1, segment.p2, weight,
                                             block.anchor, intrinsics_in_costs ? camera.params.data() : nullptr);
      const ceres::ResidualBlockId residual =
          intrinsics_in_costs
              ? problem.AddResidualBlock(cost, line_loss, pose, block.x)
              : problem.AddResidualBlock(cost, line_loss, pose, block.x, intrinsics_.at(image.camera_id));
      line_observations_.push_back({residual, id});
    }
    ++summary_.num_lines;
    solver_stats_.observations += static_cast<double>(line.track.size());
    solver_stats_.squared_tracks += static_cast<double>(line.track.size()) * static_cast<double>(line.track.size());
  }
  if (point_loss != nullptr && point_observations_.empty()) delete point_loss;
  if (line_loss != nullptr && line_observations_.empty()) delete line_loss;
  summary_.num_images = static_cast<int>(used_images.size());
  summary_.num_cameras = static_cast<int>(used_cameras.size());
  summary_.num_point_observations = static_cast<int>(point_observations_.size());
  summary_.num_line_observations = static_cast<int>(line_observations_.size());

  // Manifolds and constant blocks.
  for (auto& [image_id, pose] : poses_) {
    problem.SetManifold(pose.pose, new PoseManifold);
    if (options_.constant_poses) problem.SetParameterBlockConstant(pose.pose);
  }
  // Free intrinsics (the cost functions take them as a block): the parameters the options hold stay
  // constant through a SubsetManifold, a camera with all of them held is a constant block.
  for (const auto& [id, block] : intrinsics_) {
    const colmap::Camera& camera = model.cameras.at(id);
    const std::vector<int> constant = ConstantIntrinsics(camera.model_id, options_);
    if (constant.size() == camera.params.size()) {
      problem.SetParameterBlockConstant(block);
    } else if (!constant.empty()) {
      problem.SetManifold(block, new ceres::SubsetManifold(static_cast<int>(camera.params.size()), constant));
    }
  }
  if (options_.constant_points) {
    for (const auto& [id, xyz] : points_) problem.SetParameterBlockConstant(xyz);
  }
  if (options_.constant_lines) {
    for (auto& [id, block] : lines_) problem.SetParameterBlockConstant(block.x);
  }

  // Gauge: see the header. Needed only when poses are free and no constant structure pins the frame.
  int gauge_held_coordinates = 0;
  const bool structure_pins_frame = (options_.constant_points && summary_.num_points > 0) ||
                                    (options_.constant_lines && summary_.num_lines > 0);
  if (options_.gauge == GaugeFixing::kFirstPoseAndBaseline && !options_.constant_poses && !structure_pins_frame &&
      poses_.size() >= 2) {
    const colmap::image_t first = poses_.begin()->first;
    problem.SetParameterBlockConstant(poses_.at(first).pose);
    colmap::image_t second = first;
    double farthest = -1.0;
    for (const auto& [image_id, pose] : poses_) {
      const double distance = (centers.at(image_id) - centers.at(first)).norm();
      if (image_id != first && distance > farthest) {
        farthest = distance;
        second = image_id;
      }
    }
    colmap::Image& image = model.images.at(second);
    const Eigen::Vector3d baseline_in_cam =
        image.cam_from_world.RotationMatrix() * (centers.at(second) - centers.at(first));
    Eigen::Index coordinate = 0;
    baseline_in_cam.cwiseAbs().maxCoeff(&coordinate);
    problem.SetManifold(poses_.at(second).pose, new GaugePoseManifold(static_cast<int>(coordinate)));
    gauge_held_coordinates = 1;
  }

  summary_.num_residuals = problem.NumResiduals();
  int free_parameters = 0;
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  for (double* block : blocks) {
    if (!problem.IsParameterBlockConstant(block)) free_parameters += problem.ParameterBlockTangentSize(block);
  }
  summary_.num_free_parameters = free_parameters - gauge_held_coordinates;
  for (const auto& [image_id, pose] : poses_) {
    if (!problem.IsParameterBlockConstant(pose.pose)) ++solver_stats_.free_camera_blocks;
  }
  for (const auto& [id, block] : intrinsics_) {
    if (!problem.IsParameterBlockConstant(block)) ++solver_stats_.free_camera_blocks;
  }
  return Status::Ok();
}

double* BundleAdjuster::point_block(colmap::point3D_t id) {
  const auto it = std::lower_bound(points_.begin(), points_.end(), id,
                                   [](const std::pair<colmap::point3D_t, double*>& p, colmap::point3D_t v) { return p.first < v; });
  return it != points_.end() && it->first == id ? it->second : nullptr;
}

void BundleAdjuster::EvaluateRms(bool write, double* rms_point, double* rms_line) {
  colmap::Reconstruction& model = *reconstruction_;
  // One multithreaded evaluation of the raw residuals (no loss) per kind; residuals come back in the
  // order of the blocks, two per observation.
  auto raw_residuals = [&](const std::vector<Observation>& observations, std::vector<double>* residuals) {
    ceres::Problem::EvaluateOptions evaluate;
    evaluate.apply_loss_function = false;
    evaluate.num_threads = std::max(1, num_threads_);
    evaluate.residual_blocks.reserve(observations.size());
    for (const Observation& observation : observations) evaluate.residual_blocks.push_back(observation.id);
    residuals->clear();
    if (!observations.empty()) problem_->Evaluate(evaluate, nullptr, residuals, nullptr, nullptr);
  };
  std::vector<double> residuals;
  std::map<colmap::point3D_t, std::pair<double, int>> point_errors;
  std::map<colmap::line3D_t, std::pair<double, int>> line_errors;
  double sum_point = 0.0, sum_line = 0.0;
  raw_residuals(point_observations_, &residuals);
  for (size_t i = 0; i < point_observations_.size() && 2 * i + 1 < residuals.size(); ++i) {
    const double squared = residuals[2 * i] * residuals[2 * i] + residuals[2 * i + 1] * residuals[2 * i + 1];
    sum_point += squared;
    if (write) {
      auto& e = point_errors[point_observations_[i].element_id];
      e.first += std::sqrt(squared);
      ++e.second;
    }
  }
  raw_residuals(line_observations_, &residuals);
  for (size_t i = 0; i < line_observations_.size() && 2 * i + 1 < residuals.size(); ++i) {
    sum_line += residuals[2 * i] * residuals[2 * i] + residuals[2 * i + 1] * residuals[2 * i + 1];
    if (write) {
      auto& e = line_errors[line_observations_[i].element_id];
      e.first += std::abs(residuals[2 * i]) + std::abs(residuals[2 * i + 1]);
      e.second += 2;
    }
  }
  *rms_point = point_observations_.empty() ? 0.0 : std::sqrt(sum_point / point_observations_.size());
  *rms_line = line_observations_.empty() ? 0.0 : std::sqrt(sum_line / (2.0 * line_observations_.size()));
  if (write) {
    for (const auto& [id, e] : point_errors) model.points3D.at(id).error = e.first / e.second;
    for (const auto& [id, e] : line_errors) model.lines3D.at(id).error = e.first / e.second;
  }
}

BundleAdjustmentSummary BundleAdjuster::Solve() {
  if (problem_ == nullptr) {
    if (summary_.message.empty()) summary_.message = "Solve() called without a successful Build()";
    summary_.ok = false;
    return summary_;
  }
  colmap::Reconstruction& model = *reconstruction_;
  num_threads_ = ThreadCount(options_.num_threads);
  EvaluateRms(false, &summary_.initial_rms_point_px, &summary_.initial_rms_line_px);

  ceres::Solver::Options solver;
  solver.linear_solver_type = options_.linear_solver.value_or(ChooseLinearSolver(solver_stats_));
  if (solver.linear_solver_type == ceres::ITERATIVE_SCHUR) solver.preconditioner_type = ceres::SCHUR_JACOBI;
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
    // Eliminate points and lines first; cameras and intrinsics form the reduced system.
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    for (const auto& [id, xyz] : points_) ordering->AddElementToGroup(xyz, 0);
    for (auto& [id, block] : lines_) ordering->AddElementToGroup(block.x, 0);
    for (auto& [image_id, pose] : poses_) ordering->AddElementToGroup(pose.pose, 1);
    for (const auto& [id, block] : intrinsics_) ordering->AddElementToGroup(block, 1);
    if (ordering->NumElements() > 0 && ordering->GroupSize(0) > 0 && ordering->GroupSize(1) > 0) {
      solver.linear_solver_ordering = ordering;
    }
  }
  std::string error;
  if (!solver.IsValid(&error)) {
    summary_.ok = false;
    summary_.message = "invalid solver options (" + std::string(LinearSolverName(solver.linear_solver_type)) +
                       "): " + error;
    return summary_;
  }
  ceres::Solver::Summary ceres_summary;
  {
    const CeresLogScope log_scope(options_.verbose);
    ceres::Solve(solver, problem_.get(), &ceres_summary);
  }
  summary_.initial_cost = ceres_summary.initial_cost;
  summary_.final_cost = ceres_summary.final_cost;
  summary_.iterations = static_cast<int>(ceres_summary.iterations.size()) - 1;
  summary_.time_seconds = ceres_summary.total_time_in_seconds;
  summary_.linear_solver = ceres::LinearSolverTypeToString(ceres_summary.linear_solver_type_used);
  summary_.num_threads = solver.num_threads;
  summary_.ceres_report = ceres_summary.FullReport();
  summary_.termination = ceres_summary.termination_type;
  summary_.termination_reason = ceres_summary.message;
  summary_.ok = ceres_summary.IsSolutionUsable();
  summary_.message = ceres_summary.message;

  // Write back (Ceres leaves the parameters at the best point found).
  for (auto& [image_id, block] : poses_) {
    const double* pose = block.pose;
    colmap::Rigid3d& cam_from_world = model.images.at(image_id).cam_from_world;
    if (problem_->IsParameterBlockConstant(pose)) continue;  // bit-exact as read
    cam_from_world.rotation = Eigen::Quaterniond(pose[0], pose[1], pose[2], pose[3]).normalized();
    cam_from_world.translation = Eigen::Vector3d(pose[4], pose[5], pose[6]);
  }
  for (const auto& [id, xyz] : points_) {
    if (!problem_->IsParameterBlockConstant(xyz)) model.points3D.at(id).xyz = Eigen::Map<const Eigen::Vector3d>(xyz);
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
  EvaluateRms(true, &summary_.final_rms_point_px, &summary_.final_rms_line_px);
  return summary_;
}

BundleAdjustmentSummary AdjustBundle(const BundleAdjustmentOptions& options, colmap::Reconstruction* reconstruction) {
  BundleAdjuster adjuster(options);
  const Status status = adjuster.Build(reconstruction);
  if (!status.ok()) return adjuster.summary();
  return adjuster.Solve();
}

ceres::CallbackReturnType OneLineProgress::operator()(const ceres::IterationSummary& summary) {
  char buffer[256];
  const double rms = num_residuals_ > 0 ? std::sqrt(2.0 * summary.cost / num_residuals_) : 0.0;
  const double relative = summary.cost > 0.0 ? std::abs(summary.cost_change) / summary.cost : 0.0;
  std::snprintf(buffer, sizeof(buffer), "\riter %3d  cost %.6e  rms %.4f px  |dcost|/cost %.1e  tr %.1e  %.1f s   ",
                summary.iteration, summary.cost, rms, relative, summary.trust_region_radius,
                summary.cumulative_time_in_seconds);
  *out_ << buffer << std::flush;
  written_ = true;
  return ceres::SOLVER_CONTINUE;
}

void OneLineProgress::Finish() {
  if (written_) *out_ << "\n" << std::flush;
  written_ = false;
}

}  // namespace plucker
