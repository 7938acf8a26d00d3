// AnalyseIntrinsicsConstraint: the information of the solved problem, structure eliminated block by
// block, poses marginalised, intrinsics' covariance and what it says (conventions: the header).
#include "plucker/ceres/intrinsics_constraint.h"

#include <ceres/cost_function.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "plucker/colmap/sensor/camera_models.h"

namespace plucker {
namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A free pose or intrinsics block's place among the columns of the reduced (camera) matrix.
struct Columns {
  int offset = 0;
  int size = 0;
};

// The reduced matrix of one kind of residual (unweighted: Σ JᵀJ − Schur terms), with the kind's Σ r̃²,
// its scalar residual count m and its free structure dimension d.
struct KindInformation {
  Matrix reduced;
  double squared_sum = 0.0;
  long residuals = 0;
  long structure_dims = 0;
};

// One residual block's Jacobian with respect to one free camera-side block (pose or intrinsics).
struct CameraJacobian {
  Columns columns;
  Matrix jacobian;  // residuals × columns.size
};

// The residual blocks of `residuals`, grouped by their structure block (the one that is in neither
// `camera_side`, the pose and intrinsics blocks, free or not), in the order the groups first appear.
std::vector<std::pair<double*, std::vector<ceres::ResidualBlockId>>> GroupByStructure(
    const ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& residuals,
    const std::unordered_set<const double*>& camera_side) {
  std::vector<std::pair<double*, std::vector<ceres::ResidualBlockId>>> groups;
  std::unordered_map<double*, size_t> index;
  std::vector<double*> blocks;
  for (const ceres::ResidualBlockId id : residuals) {
    problem.GetParameterBlocksForResidualBlock(id, &blocks);
    double* structure = nullptr;
    for (double* block : blocks) {
      if (structure == nullptr && camera_side.count(block) == 0) structure = block;
    }
    const auto [it, inserted] = index.emplace(structure, groups.size());
    if (inserted) groups.emplace_back(structure, std::vector<ceres::ResidualBlockId>());
    groups[it->second].second.push_back(id);
  }
  return groups;
}

// Adds one structure block's residuals to `kind`: with J_s its Jacobian (stacked over the group's
// residuals) and J_c theirs with respect to the free camera-side blocks, the structure is eliminated
// by projecting J_c off the range of J_s, P = (I − Q Qᵀ) J_c (Q from a rank-revealing QR of J_s), and
// PᵀP is added: the Schur complement J_cᵀJ_c − J_cᵀJ_s (J_sᵀJ_s)⁻¹ J_sᵀJ_c, computed as a Gram matrix so
// that it stays positive semi-definite when J_s is ill-conditioned (a line seen nearly end-on; the
// inverse of J_sᵀJ_s squared that condition and made the reduced matrix indefinite on castle-P30), and
// a direction of the structure that no residual sees is simply not eliminated. False if Ceres fails.
bool AddStructureGroup(const ceres::Problem& problem, double* structure,
                       const std::vector<ceres::ResidualBlockId>& residuals,
                       const std::unordered_map<const double*, Columns>& camera_columns, KindInformation* kind) {
  const bool free_structure = structure != nullptr && !problem.IsParameterBlockConstant(structure);
  const int t = free_structure ? problem.ParameterBlockTangentSize(structure) : 0;
  // The group's rows: per residual block its structure Jacobian and its camera-side Jacobians.
  std::vector<Columns> touched;  // the camera-side blocks, each once, in order of appearance
  std::vector<std::vector<CameraJacobian>> rows_camera;
  std::vector<Matrix> rows_structure;
  std::vector<double*> blocks;
  std::vector<Matrix> jacobians;
  std::vector<double*> pointers;
  std::vector<double> r;
  int num_rows = 0;
  for (const ceres::ResidualBlockId id : residuals) {
    problem.GetParameterBlocksForResidualBlock(id, &blocks);
    const int m = problem.GetCostFunctionForResidualBlock(id)->num_residuals();
    jacobians.assign(blocks.size(), Matrix());
    pointers.assign(blocks.size(), nullptr);
    for (size_t i = 0; i < blocks.size(); ++i) {
      if (problem.IsParameterBlockConstant(blocks[i])) continue;
      jacobians[i].resize(m, problem.ParameterBlockTangentSize(blocks[i]));
      pointers[i] = jacobians[i].data();
    }
    r.assign(m, 0.0);
    double cost = 0.0;
    if (!problem.EvaluateResidualBlock(id, /*apply_loss_function=*/true, &cost, r.data(), pointers.data())) {
      return false;
    }
    for (double value : r) kind->squared_sum += value * value;
    kind->residuals += m;
    num_rows += m;
    rows_structure.push_back(Matrix::Zero(m, t));
    rows_camera.emplace_back();
    for (size_t i = 0; i < blocks.size(); ++i) {
      if (pointers[i] == nullptr) continue;
      if (blocks[i] == structure) {
        rows_structure.back() = jacobians[i];
        continue;
      }
      const auto it = camera_columns.find(blocks[i]);
      if (it == camera_columns.end()) continue;
      rows_camera.back().push_back({it->second, jacobians[i]});
      const bool seen =
          std::any_of(touched.begin(), touched.end(), [&](const Columns& c) { return c.offset == it->second.offset; });
      if (!seen) touched.push_back(it->second);
    }
  }
  // Local columns of the touched blocks, then the stacked J_c and J_s.
  std::vector<int> local(touched.size());
  int width = 0;
  for (size_t k = 0; k < touched.size(); ++k) local[k] = std::exchange(width, width + touched[k].size);
  if (width == 0) return true;
  Eigen::MatrixXd jc = Eigen::MatrixXd::Zero(num_rows, width), js(num_rows, t);
  int row = 0;
  for (size_t b = 0; b < rows_camera.size(); ++b) {
    const int m = static_cast<int>(rows_structure[b].rows());
    js.middleRows(row, m) = rows_structure[b];
    for (const CameraJacobian& a : rows_camera[b]) {
      const size_t k =
          std::find_if(touched.begin(), touched.end(), [&](const Columns& c) { return c.offset == a.columns.offset; }) -
          touched.begin();
      jc.block(row, local[k], m, a.columns.size) += a.jacobian;
    }
    row += m;
  }
  if (t > 0) {
    kind->structure_dims += t;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(js);
    const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(num_rows, qr.rank());
    jc -= q * (q.transpose() * jc);
  }
  const Eigen::MatrixXd gram = jc.transpose() * jc;
  for (size_t a = 0; a < touched.size(); ++a) {
    for (size_t b = 0; b < touched.size(); ++b) {
      kind->reduced.block(touched[a].offset, touched[b].offset, touched[a].size, touched[b].size) +=
          gram.block(local[a], local[b], touched[a].size, touched[b].size);
    }
  }
  return true;
}

// σ̂² of a kind: Σ r̃² / (m − d); 0 when the kind has no redundancy (then it carries no information on
// the cameras: every structure block absorbs its residuals).
double KindVariance(const KindInformation& kind) {
  const long redundancy = kind.residuals - kind.structure_dims;
  return redundancy > 0 ? kind.squared_sum / static_cast<double>(redundancy) : 0.0;
}

// The covariance of the intrinsics from their information `m` (a pseudo-inverse on the unit-diagonal
// scaling; a parameter with a component along a direction of no information gets +inf variance).
Eigen::MatrixXd IntrinsicsCovariance(const Eigen::MatrixXd& m) {
  const int n = static_cast<int>(m.rows());
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) scale[i] = m(i, i) > 0.0 ? 1.0 / std::sqrt(m(i, i)) : 0.0;
  const Eigen::MatrixXd c = scale.asDiagonal() * m * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(c);
  Eigen::MatrixXd inverse = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd null_weight = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd v = eigen.eigenvectors().col(k);
    if (eigen.eigenvalues()[k] > 1e-12) {
      inverse += v * v.transpose() / eigen.eigenvalues()[k];
    } else {
      null_weight += v.cwiseAbs2();
    }
  }
  Eigen::MatrixXd covariance = scale.asDiagonal() * inverse * scale.asDiagonal();
  for (int i = 0; i < n; ++i) {
    if (scale[i] == 0.0 || null_weight[i] > 1e-6) covariance(i, i) = kInf;
  }
  return covariance;
}

std::vector<std::string> ParameterNames(int model_id) {
  std::vector<std::string> names;
  std::stringstream info(colmap::CameraModelParamsInfo(model_id));
  std::string name;
  while (std::getline(info, name, ',')) {
    name.erase(0, name.find_first_not_of(' '));
    names.push_back(name);
  }
  return names;
}

// One camera's entries from the joint covariance (rows `offset` … of `covariance`).
CameraIntrinsicsConstraint DescribeCamera(const colmap::Camera& camera, const std::vector<int>& free,
                                          const double* values, const Eigen::MatrixXd& covariance, int offset,
                                          const IntrinsicsConstraintOptions& options) {
  CameraIntrinsicsConstraint out;
  out.camera_id = camera.camera_id;
  out.model = camera.ModelName();
  const std::vector<std::string> names = ParameterNames(camera.model_id);
  colmap::Camera solved = camera;
  solved.params.assign(values, values + camera.params.size());
  const int n = static_cast<int>(free.size());
  for (int j = 0; j < n; ++j) {
    IntrinsicParameterConstraint p;
    p.index = free[j];
    p.name = p.index < static_cast<int>(names.size()) ? names[p.index] : "param" + std::to_string(p.index);
    p.value = values[p.index];
    p.sigma = std::sqrt(covariance(offset + j, offset + j));
    p.corner_shift_px = CornerShiftPx(solved, p.index, p.sigma);
    for (int k = 0; k < n; ++k) {
      const double sk = std::sqrt(covariance(offset + k, offset + k));
      if (k == j || !std::isfinite(p.sigma) || !std::isfinite(sk) || p.sigma == 0.0 || sk == 0.0) continue;
      const double rho = covariance(offset + j, offset + k) / (p.sigma * sk);
      if (p.partner.empty() || std::abs(rho) > std::abs(p.correlation)) {
        p.partner = free[k] < static_cast<int>(names.size()) ? names[free[k]] : "param" + std::to_string(free[k]);
        p.correlation = std::clamp(rho, -1.0, 1.0);
      }
    }
    char buffer[160];
    if (!std::isfinite(p.sigma)) {
      p.poorly_constrained = true;
      p.reason = "not determined by the data (no information along it)";
    } else if (p.corner_shift_px > options.max_corner_shift_px) {
      p.poorly_constrained = true;
      std::snprintf(buffer, sizeof(buffer), "1 sigma moves an image corner by %.3g px (> %.3g px)", p.corner_shift_px,
                    options.max_corner_shift_px);
      p.reason = buffer;
    }
    out.parameters.push_back(std::move(p));
  }
  return out;
}

}  // namespace

double CornerShiftPx(const colmap::Camera& camera, int index, double delta) {
  if (!std::isfinite(delta)) return kInf;
  const int num_focal = colmap::CameraModelNumFocalParams(camera.model_id);
  const double width = camera.width > 0 ? static_cast<double>(camera.width) : 2.0 * camera.params[num_focal];
  const double height = camera.height > 0 ? static_cast<double>(camera.height) : 2.0 * camera.params[num_focal + 1];
  const std::array<Eigen::Vector2d, 4> corners = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(width, 0.0),
                                                  Eigen::Vector2d(0.0, height), Eigen::Vector2d(width, height)};
  const double step = 1e-6 * std::max(1.0, std::abs(camera.params[index]));
  std::vector<double> plus = camera.params, minus = camera.params;
  plus[index] += step;
  minus[index] -= step;
  double shift = 0.0;
  for (const Eigen::Vector2d& corner : corners) {
    const Eigen::Vector3d ray = camera.CamFromImg(corner);
    const Eigen::Vector2d derivative = (colmap::CameraModelImgFromCam(camera.model_id, plus, ray) -
                                        colmap::CameraModelImgFromCam(camera.model_id, minus, ray)) /
                                       (2.0 * step);
    shift = std::max(shift, derivative.norm() * std::abs(delta));
  }
  return shift;
}

int IntrinsicsConstraintReport::NumPoorlyConstrained() const {
  int count = 0;
  for (const CameraIntrinsicsConstraint& camera : cameras) {
    for (const IntrinsicParameterConstraint& p : camera.parameters) count += p.poorly_constrained ? 1 : 0;
  }
  return count;
}

std::vector<std::string> IntrinsicsConstraintReport::PoorlyConstrainedLines() const {
  std::vector<std::string> lines;
  for (const CameraIntrinsicsConstraint& camera : cameras) {
    for (const IntrinsicParameterConstraint& p : camera.parameters) {
      if (!p.poorly_constrained) continue;
      char buffer[400];
      std::snprintf(buffer, sizeof(buffer), "camera %u (%s) %s = %.6g +/- %.3g: %s", camera.camera_id,
                    camera.model.c_str(), p.name.c_str(), p.value, p.sigma, p.reason.c_str());
      std::string line = buffer;
      if (!p.partner.empty() && std::abs(p.correlation) >= 0.9) {
        std::snprintf(buffer, sizeof(buffer), "; correlated with %s (%.3f)", p.partner.c_str(), p.correlation);
        line += buffer;
      }
      lines.push_back(line);
    }
  }
  return lines;
}

IntrinsicsConstraintReport AnalyseIntrinsicsConstraint(const IntrinsicsConstraintProblem& in,
                                                       const colmap::Reconstruction& model,
                                                       const IntrinsicsConstraintOptions& options) {
  IntrinsicsConstraintReport report;
  const ceres::Problem& problem = *in.problem;
  // Columns: the free poses first, then the free intrinsics.
  std::unordered_map<const double*, Columns> columns;
  int num_pose_columns = 0, num_columns = 0;
  for (double* pose : in.poses) {
    if (problem.IsParameterBlockConstant(pose)) continue;
    columns[pose] = {num_columns, problem.ParameterBlockTangentSize(pose)};
    num_columns += columns[pose].size;
  }
  num_pose_columns = num_columns;
  std::vector<const IntrinsicsConstraintProblem::Intrinsics*> free_intrinsics;
  for (const IntrinsicsConstraintProblem::Intrinsics& intrinsics : in.intrinsics) {
    if (problem.IsParameterBlockConstant(intrinsics.block)) continue;
    columns[intrinsics.block] = {num_columns, problem.ParameterBlockTangentSize(intrinsics.block)};
    num_columns += columns[intrinsics.block].size;
    free_intrinsics.push_back(&intrinsics);
  }
  if (free_intrinsics.empty()) return report;
  if (num_pose_columns > 0 && !in.gauge_fixed) {
    report.not_analysed = "the gauge is not fixed (free poses without a held frame)";
    return report;
  }
  if (num_columns > kMaxIntrinsicsConstraintColumns) {
    report.not_analysed = std::to_string(num_columns) +
                          " free camera parameters, more than the dense analysis takes (" +
                          std::to_string(kMaxIntrinsicsConstraintColumns) + ")";
    return report;
  }
  std::unordered_set<const double*> camera_side(in.poses.begin(), in.poses.end());
  for (const IntrinsicsConstraintProblem::Intrinsics& intrinsics : in.intrinsics) camera_side.insert(intrinsics.block);
  KindInformation points, lines;
  for (KindInformation* kind : {&points, &lines}) kind->reduced = Matrix::Zero(num_columns, num_columns);
  const std::pair<const std::vector<ceres::ResidualBlockId>*, KindInformation*> kinds[] = {
      {&in.point_residuals, &points}, {&in.line_residuals, &lines}};
  for (const auto& [residuals, kind] : kinds) {
    for (const auto& [structure, group] : GroupByStructure(problem, *residuals, camera_side)) {
      if (!AddStructureGroup(problem, structure, group, columns, kind)) {
        report.not_analysed = "a residual failed to evaluate at the solution";
        return report;
      }
    }
  }
  const double point_variance = KindVariance(points), line_variance = KindVariance(lines);
  report.point_sigma_px = std::sqrt(point_variance);
  report.line_sigma_px = std::sqrt(line_variance);
  Matrix s = Matrix::Zero(num_columns, num_columns);
  if (point_variance > 0.0) s += points.reduced / point_variance;
  if (line_variance > 0.0) s += lines.reduced / line_variance;
  // The held gauge coordinate's column is exactly zero: a unit diagonal decouples it (see the header).
  for (int i = 0; i < num_pose_columns; ++i) {
    if (s(i, i) == 0.0) s(i, i) = 1.0;
  }
  const int ni = num_columns - num_pose_columns;
  Eigen::MatrixXd information = s.bottomRightCorner(ni, ni);
  if (num_pose_columns > 0) {
    const Eigen::MatrixXd spp = s.topLeftCorner(num_pose_columns, num_pose_columns);
    const Eigen::LLT<Eigen::MatrixXd> llt(spp);
    if (llt.info() != Eigen::Success) {
      report.not_analysed = "the poses are not determined by the data at the solution";
      return report;
    }
    const Eigen::MatrixXd spi = s.topRightCorner(num_pose_columns, ni);
    information -= spi.transpose() * llt.solve(spi);
  }
  information = 0.5 * (information + information.transpose());
  const Eigen::MatrixXd covariance = IntrinsicsCovariance(information);
  for (const IntrinsicsConstraintProblem::Intrinsics* intrinsics : free_intrinsics) {
    const int offset = columns.at(intrinsics->block).offset - num_pose_columns;
    report.cameras.push_back(DescribeCamera(model.cameras.at(intrinsics->camera_id), intrinsics->free,
                                            intrinsics->block, covariance, offset, options));
  }
  std::sort(report.cameras.begin(), report.cameras.end(),
            [](const auto& a, const auto& b) { return a.camera_id < b.camera_id; });
  report.analysed = true;
  return report;
}

}  // namespace plucker
