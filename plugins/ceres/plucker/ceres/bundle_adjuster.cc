// BundleAdjuster: Build (the checks, the parameter blocks, the residuals, manifolds, constant blocks and
// the gauge, in that order). Solve and the write-back: bundle_adjuster_solve.cc.
#include "plucker/ceres/bundle_adjuster.h"

#include <ceres/loss_function.h>
#include <ceres/manifold.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "plucker/base/parallel_for.h"
#include "plucker/ceres/bundle_adjustment_checks.h"
#include "plucker/ceres/elimination_slots.h"
#include "plucker/ceres/gauge_pose_manifold.h"
#include "plucker/ceres/line_reprojection_cost.h"
#include "plucker/ceres/point_reprojection_cost.h"

namespace plucker {
namespace {

// Scene scale: RMS distance of the camera centres from their centroid (1 with fewer than two images or
// all centres at one point). `centers`: each image's projection centre.
double SceneScale(const colmap::Reconstruction& model, std::map<colmap::image_t, Eigen::Vector3d>* centers) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& [id, image] : model.images) {
    (*centers)[id] = image.ProjectionCenter();
    centroid += (*centers)[id];
  }
  if (!centers->empty()) centroid /= static_cast<double>(centers->size());
  double scale = 0.0;
  for (const auto& [id, center] : *centers) scale += (center - centroid).squaredNorm();
  scale = centers->size() > 1 ? std::sqrt(scale / centers->size()) : 1.0;
  if (!(scale > 0.0)) scale = 1.0;
  return scale;
}

// True if the centres include two that are distinct (relative to the scene scale).
bool HasTwoDistinctCenters(const std::vector<Eigen::Vector3d>& centers, double scale) {
  for (size_t i = 1; i < centers.size(); ++i) {
    if ((centers[i] - centers[0]).norm() > 1e-9 * scale) return true;
  }
  return false;
}

// A kind of residual's robust loss (nullptr for none), its cost multiplied by `weight` (ScaledLoss,
// only when weight is not 1, so that the unweighted problem is the one it always was). One per kind:
// the problem owns it.
ceres::LossFunction* MakeLoss(const ResidualLoss& kind, double weight = 1.0) {
  ceres::LossFunction* loss = nullptr;
  switch (kind.loss) {
    case RobustLoss::kNone: break;
    case RobustLoss::kHuber: loss = new ceres::HuberLoss(kind.scale_px); break;
    case RobustLoss::kCauchy: loss = new ceres::CauchyLoss(kind.scale_px); break;
  }
  if (weight == 1.0) return loss;
  return new ceres::ScaledLoss(loss, weight, ceres::TAKE_OWNERSHIP);
}

bool PositiveFinite(double value) { return value > 0.0 && std::isfinite(value); }

// The mean length of every segment of every line track in the model (observable or not), 0 without any.
double MeanSegmentLength(const colmap::Reconstruction& model) {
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
  return mean_length;
}

// The next `n` doubles of the parameter buffer.
double* Take(double** next, size_t n) {
  double* block = *next;
  *next += n;
  return block;
}

// The key of EliminationSlots for each of `ids` in `elements` (points3D or lines3D): the lowest image id
// of its track.
template <typename Id, typename Elements>
std::vector<uint32_t> LowestImageIds(const std::vector<Id>& ids, const Elements& elements) {
  std::vector<uint32_t> keys;
  keys.reserve(ids.size());
  for (const Id id : ids) {
    uint32_t lowest = std::numeric_limits<uint32_t>::max();
    for (const auto& element : elements.at(id).track) lowest = std::min<uint32_t>(lowest, element.image_id);
    keys.push_back(lowest);
  }
  return keys;
}

void AddTrack(size_t track_length, LinearSolverStats* stats) {
  stats->observations += static_cast<double>(track_length);
  stats->squared_tracks += static_cast<double>(track_length) * static_cast<double>(track_length);
}

}  // namespace

BundleAdjuster::BundleAdjuster(BundleAdjustmentOptions options) : options_(std::move(options)) {}
BundleAdjuster::~BundleAdjuster() = default;

Status BundleAdjuster::Build(colmap::Reconstruction* reconstruction) {
  Clear();
  if (Status status = CheckModelForAdjustment(*reconstruction); !status.ok()) return Refuse(status.message());
  if (!PositiveFinite(options_.loss_scale_px) || !PositiveFinite(PointLoss(options_).scale_px) ||
      !PositiveFinite(LineLoss(options_).scale_px)) {
    return Refuse("the robust loss scale must be a positive number of pixels");
  }
  if (!PositiveFinite(options_.line_weight)) return Refuse("the line weight must be a positive number");
  reconstruction_ = reconstruction;
  std::map<colmap::image_t, Eigen::Vector3d> centers;
  const double scale = SceneScale(*reconstruction, &centers);

  num_threads_ = ThreadCount(options_.num_threads);
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  // The adjuster owns its cost functions (AdoptCostFunction): a problem that owns them counts each in
  // a std::map (Ceres 2.1), 16 ms of the 87 ms build of 160,000 residuals.
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_ = std::make_unique<ceres::Problem>(problem_options);

  // With constant intrinsics the cost functions hold them (no intrinsics block; see the header).
  const bool intrinsics_in_costs = HoldsAllIntrinsics(options_);
  const Selection selection = SelectObservable(centers, scale);
  if (Status status = CopyParameterBlocks(selection, scale, intrinsics_in_costs); !status.ok()) return status;
  AddPointResiduals(MakeLoss(PointLoss(options_)), intrinsics_in_costs);
  AddLineResiduals(MakeLoss(LineLoss(options_), options_.line_weight), intrinsics_in_costs);
  summary_.num_images = static_cast<int>(selection.used_images.size());
  summary_.num_cameras = static_cast<int>(selection.used_cameras.size());
  summary_.num_point_observations = static_cast<int>(point_observations_.size());
  summary_.num_line_observations = static_cast<int>(line_observations_.size());

  SetPoseManifolds();
  SetIntrinsicsManifolds();
  SetStructureConstant();
  CountProblem(FixGauge(centers));
  return Status::Ok();
}

void BundleAdjuster::Clear() {
  summary_ = BundleAdjustmentSummary();
  problem_.reset();
  cost_functions_.clear();  // after the problem that refers to them
  poses_.clear();
  lines_.clear();
  points_.clear();
  intrinsics_.clear();
  parameters_.clear();
  point_observations_.clear();
  line_observations_.clear();
  sample_observations_.clear();
  solver_stats_ = LinearSolverStats();
  gauge_free_ = false;
}

Status BundleAdjuster::Refuse(const std::string& why) {
  summary_.message = "refusing to adjust: " + why;
  return Status::Error(summary_.message);
}

BundleAdjuster::Selection BundleAdjuster::SelectObservable(const std::map<colmap::image_t, Eigen::Vector3d>& centers,
                                                           double scale) {
  const colmap::Reconstruction& model = *reconstruction_;
  Selection selection;
  std::vector<Eigen::Vector3d> track_centers;
  for (const auto& [id, point] : model.points3D) {
    track_centers.clear();
    for (const colmap::TrackElement& element : point.track) track_centers.push_back(centers.at(element.image_id));
    if (!HasTwoDistinctCenters(track_centers, scale)) {
      summary_.unobservable_points.push_back(id);
      continue;
    }
    selection.point_ids.push_back(id);
    for (const colmap::TrackElement& element : point.track) selection.used_images.insert(element.image_id);
  }
  for (const auto& [id, line] : model.lines3D) {
    track_centers.clear();
    for (const colmap::LineTrackElement& element : line.track) track_centers.push_back(centers.at(element.image_id));
    if (!HasTwoDistinctCenters(track_centers, scale)) {
      summary_.unobservable_lines.push_back(id);
      continue;
    }
    selection.line_ids.push_back(id);
    for (const colmap::LineTrackElement& element : line.track) selection.used_images.insert(element.image_id);
  }
  for (const colmap::image_t image_id : selection.used_images) {
    selection.used_cameras.insert(model.images.at(image_id).camera_id);
  }
  return selection;
}

// Every parameter block lives in one buffer, in a fixed order: points, lines, poses, intrinsics; poses
// and intrinsics by id, points and lines in the slots of EliminationSlots (by id with one thread). Ceres
// orders the blocks of an elimination group by address (ParameterBlockOrdering holds
// std::set<double*>), and that order sets the rounding of the Schur complement: with the blocks in
// the model's own allocations the last bits of a solve depended on where the heap put them (two
// processes reading the same model could differ by 1e-17). Here the addresses follow the ids.
Status BundleAdjuster::CopyParameterBlocks(const Selection& selection, double scale, bool intrinsics_in_costs) {
  const colmap::Reconstruction& model = *reconstruction_;
  size_t size = 3 * selection.point_ids.size() + kOrthonormalLineAmbientSize * selection.line_ids.size() +
                7 * selection.used_images.size();
  if (!intrinsics_in_costs) {
    for (const colmap::camera_t id : selection.used_cameras) size += model.cameras.at(id).params.size();
  }
  parameters_.assign(size, 0.0);
  double* next = parameters_.data();
  // The slots matter only for the reduced camera matrix: with no free camera block there is none, and
  // the blocks stay in id order.
  const int work_items = options_.constant_poses && intrinsics_in_costs ? 1 : num_threads_;
  CopyPointBlocks(selection.point_ids, work_items, &next);
  if (Status status = CopyLineBlocks(selection.line_ids, scale, work_items, &next); !status.ok()) return status;
  CopyPoseBlocks(selection.used_images, &next);
  if (!intrinsics_in_costs) CopyIntrinsicsBlocks(selection.used_cameras, &next);
  return Status::Ok();
}

void BundleAdjuster::CopyPointBlocks(const std::vector<colmap::point3D_t>& ids, int work_items, double** next) {
  const std::vector<size_t> slots = EliminationSlots(LowestImageIds(ids, reconstruction_->points3D), work_items, 0);
  double* base = Take(next, 3 * ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    const colmap::point3D_t id = ids[i];
    double* xyz = base + 3 * slots[i];
    const Eigen::Vector3d& value = reconstruction_->points3D.at(id).xyz;
    std::copy(value.data(), value.data() + 3, xyz);
    points_.emplace_back(id, xyz);
  }
}

// Each line in its own anchor frame (LineAnchor: see the header).
Status BundleAdjuster::CopyLineBlocks(const std::vector<colmap::line3D_t>& ids, double scale, int work_items,
                                      double** next) {
  // The lines' chunks follow the free points' (constant blocks leave the solver's program).
  const std::vector<size_t> slots = EliminationSlots(LowestImageIds(ids, reconstruction_->lines3D), work_items,
                                                     options_.constant_points ? 0 : points_.size());
  double* base = Take(next, kOrthonormalLineAmbientSize * ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    const colmap::line3D_t id = ids[i];
    LineBlock& block = lines_[id];
    block.x = base + kOrthonormalLineAmbientSize * slots[i];
    const PluckerLine world_line = reconstruction_->lines3D.at(id).line.Normalized();
    block.anchor = MakeLineAnchor(world_line, scale);
    if (!PluckerToOrthonormal(LineInAnchorFrame(world_line, block.anchor).coords(), block.x)) {
      problem_.reset();
      return Refuse("line3D " + std::to_string(id) + " is not a valid line");
    }
  }
  return Status::Ok();
}

void BundleAdjuster::CopyPoseBlocks(const std::set<colmap::image_t>& ids, double** next) {
  for (const colmap::image_t image_id : ids) {
    double* pose = Take(next, 7);
    const colmap::Rigid3d& cam_from_world = reconstruction_->images.at(image_id).cam_from_world;
    const Eigen::Quaterniond q = cam_from_world.UnitRotation();  // safe for any finite non-zero quaternion
    const Eigen::Vector3d& t = cam_from_world.translation;
    const double values[7] = {q.w(), q.x(), q.y(), q.z(), t.x(), t.y(), t.z()};
    std::copy(values, values + 7, pose);
    poses_[image_id].pose = pose;
  }
}

void BundleAdjuster::CopyIntrinsicsBlocks(const std::set<colmap::camera_t>& ids, double** next) {
  for (const colmap::camera_t id : ids) {
    const std::vector<double>& params = reconstruction_->cameras.at(id).params;
    double* block = Take(next, params.size());
    std::copy(params.begin(), params.end(), block);
    intrinsics_[id] = block;
  }
}

// One residual block per keypoint of each point track, point by point in slot order (id order with one thread): (pose,
// xyz) or (pose, xyz, intrinsics). The problem owns `loss` once a residual uses it.
void BundleAdjuster::AddPointResiduals(ceres::LossFunction* loss, bool intrinsics_in_costs) {
  const colmap::Reconstruction& model = *reconstruction_;
  // In slot order (by id with one thread): the order in which Ceres evaluates and eliminates them, so
  // that the cost functions and Ceres' residual blocks lie in memory in the order they are visited.
  std::vector<std::pair<colmap::point3D_t, double*>> by_slot = points_;
  std::sort(by_slot.begin(), by_slot.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  // Each used image with its camera and pose block: one lookup per observation instead of three.
  struct View {
    const colmap::Image* image;
    const colmap::Camera* camera;
    double* pose;
  };
  std::map<colmap::image_t, View> views;
  for (const auto& [image_id, block] : poses_) {
    const colmap::Image& image = model.images.at(image_id);
    views.emplace(image_id, View{&image, &model.cameras.at(image.camera_id), block.pose});
  }
  for (const auto& [id, xyz] : by_slot) {
    const colmap::Point3D& point = model.points3D.at(id);
    for (const colmap::TrackElement& element : point.track) {
      const View& view = views.at(element.image_id);
      const colmap::Image& image = *view.image;
      const colmap::Camera& camera = *view.camera;
      double* pose = view.pose;
      const Eigen::Vector2d& observed = image.points2D[element.point2D_idx].xy;
      const ceres::ResidualBlockId block =
          intrinsics_in_costs ? problem_->AddResidualBlock(AdoptCostFunction(CreateAnalyticPointReprojectionCost(
                                                               camera.model_id, observed, camera.params.data())),
                                                           loss, pose, xyz)
                              : problem_->AddResidualBlock(
                                    AdoptCostFunction(CreateAnalyticPointReprojectionCost(camera.model_id, observed)),
                                    loss, pose, xyz, intrinsics_.at(image.camera_id));
      point_observations_.push_back({block, id});
    }
    ++summary_.num_points;
    AddTrack(point.track.size(), &solver_stats_);
  }
  if (loss != nullptr && point_observations_.empty()) delete loss;
}

// Line by line in slot order (id order with one thread): its block (on OrthonormalLineManifold), then one residual
// block per segment of its track: (pose, line) or (pose, line, intrinsics), optionally weighted by √(length / mean
// length). The problem owns `loss` once a residual uses it.
void BundleAdjuster::AddLineResiduals(ceres::LossFunction* loss, bool intrinsics_in_costs) {
  const colmap::Reconstruction& model = *reconstruction_;
  const double mean_length = MeanSegmentLength(model);
  const bool use_samples = options_.use_segment_samples && !intrinsics_in_costs;
  std::vector<std::pair<colmap::line3D_t, const LineBlock*>> by_slot;  // as AddPointResiduals
  for (const auto& [id, block] : lines_) by_slot.emplace_back(id, &block);
  std::sort(by_slot.begin(), by_slot.end(), [](const auto& a, const auto& b) { return a.second->x < b.second->x; });
  for (const auto& [id, line_block] : by_slot) {
    const LineBlock& block = *line_block;
    const colmap::Line3D& line = model.lines3D.at(id);
    problem_->AddParameterBlock(block.x, kOrthonormalLineAmbientSize, new OrthonormalLineManifold);
    for (const colmap::LineTrackElement& element : line.track) {
      const colmap::LineSegment2D& segment = model.segments2D.at({element.image_id, element.segment_id});
      const colmap::Image& image = model.images.at(element.image_id);
      const colmap::Camera& camera = model.cameras.at(image.camera_id);
      double* pose = poses_.at(element.image_id).pose;
      const double weight = options_.weight_lines_by_length && mean_length > 0.0
                                ? std::sqrt((segment.p2 - segment.p1).norm() / mean_length)
                                : 1.0;
      ceres::CostFunction* cost = AdoptCostFunction(
          CreateAnalyticLineReprojectionCost(camera.model_id, PoseLayout::kPose, segment.p1, segment.p2, weight,
                                             block.anchor, intrinsics_in_costs ? camera.params.data() : nullptr));
      const ceres::ResidualBlockId residual =
          intrinsics_in_costs ? problem_->AddResidualBlock(cost, loss, pose, block.x)
                              : problem_->AddResidualBlock(cost, loss, pose, block.x, intrinsics_.at(image.camera_id));
      line_observations_.push_back({residual, id});
      if (use_samples) AddSampleResiduals(id, segment, camera, pose, block, weight, loss);
    }
    ++summary_.num_lines;
    AddTrack(line.track.size(), &solver_stats_);
  }
  if (loss != nullptr && line_observations_.empty()) delete loss;
}

// The segment's interior samples two by two (an odd last one alone at weight 1/√2: the same cost as one
// residual), in the line residual's layout with the intrinsics block (they are used only when it is free).
void BundleAdjuster::AddSampleResiduals(colmap::line3D_t id, const colmap::LineSegment2D& segment,
                                        const colmap::Camera& camera, double* pose, const LineBlock& block,
                                        double weight, ceres::LossFunction* loss) {
  const std::vector<Eigen::Vector2d>& samples = segment.samples;
  for (size_t i = 0; i < samples.size(); i += 2) {
    const bool pair = i + 1 < samples.size();
    ceres::CostFunction* cost = AdoptCostFunction(CreateAnalyticLineReprojectionCost(
        camera.model_id, PoseLayout::kPose, samples[i], pair ? samples[i + 1] : samples[i],
        pair ? weight : weight * std::sqrt(0.5), block.anchor));
    sample_observations_.push_back(
        {problem_->AddResidualBlock(cost, loss, pose, block.x, intrinsics_.at(camera.camera_id)), id});
  }
  summary_.num_segment_samples += static_cast<int>(samples.size());
}

void BundleAdjuster::SetPoseManifolds() {
  for (auto& [image_id, pose] : poses_) {
    problem_->SetManifold(pose.pose, new PoseManifold);
    if (options_.constant_poses) problem_->SetParameterBlockConstant(pose.pose);
  }
}

// Free intrinsics (the cost functions take them as a block): the parameters the options hold stay
// constant through a SubsetManifold, a camera with all of them held is a constant block.
void BundleAdjuster::SetIntrinsicsManifolds() {
  for (const auto& [id, block] : intrinsics_) {
    const colmap::Camera& camera = reconstruction_->cameras.at(id);
    const std::vector<int> constant = ConstantIntrinsics(camera.model_id, options_);
    if (constant.size() == camera.params.size()) {
      problem_->SetParameterBlockConstant(block);
    } else if (!constant.empty()) {
      problem_->SetManifold(block, new ceres::SubsetManifold(static_cast<int>(camera.params.size()), constant));
    }
  }
}

void BundleAdjuster::SetStructureConstant() {
  if (options_.constant_points) {
    for (const auto& [id, xyz] : points_) problem_->SetParameterBlockConstant(xyz);
  }
  if (options_.constant_lines) {
    for (auto& [id, block] : lines_) problem_->SetParameterBlockConstant(block.x);
  }
}

// Gauge: see the header. Needed only when poses are free and no constant structure pins the frame.
int BundleAdjuster::FixGauge(const std::map<colmap::image_t, Eigen::Vector3d>& centers) {
  const bool structure_pins_frame =
      (options_.constant_points && summary_.num_points > 0) || (options_.constant_lines && summary_.num_lines > 0);
  gauge_free_ = options_.gauge == GaugeFixing::kNone && !options_.constant_poses && !structure_pins_frame;
  if (options_.gauge != GaugeFixing::kFirstPoseAndBaseline || options_.constant_poses || structure_pins_frame ||
      poses_.size() < 2) {
    return 0;
  }
  std::vector<colmap::image_t> image_ids;
  for (const auto& [image_id, pose] : poses_) image_ids.push_back(image_id);
  const PoseGauge gauge = ChoosePoseGauge(image_ids, centers, *reconstruction_);
  problem_->SetParameterBlockConstant(poses_.at(gauge.first).pose);
  problem_->SetManifold(poses_.at(gauge.second).pose, new GaugePoseManifold(gauge.held_coordinate));
  return 1;
}

// The summary's residual and free-parameter counts, and the free camera blocks of the solver choice.
void BundleAdjuster::CountProblem(int gauge_held_coordinates) {
  const ceres::Problem& problem = *problem_;
  summary_.num_residuals = problem.NumResiduals();
  // Points and lines are constant only by the options (SetStructureConstant); asking the problem about
  // each of 20,000 blocks costs a map lookup apiece.
  int free_parameters = 0;
  if (!options_.constant_points) free_parameters += 3 * static_cast<int>(points_.size());
  if (!options_.constant_lines) free_parameters += kOrthonormalLineTangentSize * static_cast<int>(lines_.size());
  for (const auto& [image_id, pose] : poses_) {
    if (problem.IsParameterBlockConstant(pose.pose)) continue;
    free_parameters += problem.ParameterBlockTangentSize(pose.pose);
    ++solver_stats_.free_camera_blocks;
  }
  for (const auto& [id, block] : intrinsics_) {
    if (problem.IsParameterBlockConstant(block)) continue;
    free_parameters += problem.ParameterBlockTangentSize(block);
    ++solver_stats_.free_camera_blocks;
  }
  summary_.num_free_parameters = free_parameters - gauge_held_coordinates;
}

ceres::CostFunction* BundleAdjuster::AdoptCostFunction(ceres::CostFunction* cost) {
  cost_functions_.emplace_back(cost);
  return cost;
}

double* BundleAdjuster::point_block(colmap::point3D_t id) {
  const auto it =
      std::lower_bound(points_.begin(), points_.end(), id,
                       [](const std::pair<colmap::point3D_t, double*>& p, colmap::point3D_t v) { return p.first < v; });
  return it != points_.end() && it->first == id ? it->second : nullptr;
}

}  // namespace plucker
