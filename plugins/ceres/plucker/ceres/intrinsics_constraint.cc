// AnalyseIntrinsicsConstraint: the information of the solved problem, structure eliminated block by
// block, poses marginalised, intrinsics' covariance and what it says (conventions: the header).
#include "plucker/ceres/intrinsics_constraint.h"

#include <ceres/cost_function.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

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

// The pseudo-inverse of a small symmetric positive semi-definite matrix (structure blocks: a line seen
// edge-on in every view has a direction its segments do not see).
Matrix PseudoInverse(const Matrix& h) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(h);
  const Eigen::VectorXd& values = eigen.eigenvalues();
  const double floor = 1e-12 * std::max(values.maxCoeff(), 0.0);
  Eigen::VectorXd inverse = Eigen::VectorXd::Zero(values.size());
  for (int i = 0; i < values.size(); ++i) {
    if (values[i] > floor && values[i] > 0.0) inverse[i] = 1.0 / values[i];
  }
  return eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose();
}

// Adds one structure block's residuals to `kind`: their direct camera-side terms JᵀJ, then minus the
// Schur term G H⁻¹ Gᵀ of the structure block (H = Σ J_sᵀJ_s, G = Σ J_cᵀJ_s). False if Ceres fails.
bool AddStructureGroup(const ceres::Problem& problem, double* structure,
                       const std::vector<ceres::ResidualBlockId>& residuals,
                       const std::unordered_map<const double*, Columns>& camera_columns, KindInformation* kind) {
  const bool free_structure = structure != nullptr && !problem.IsParameterBlockConstant(structure);
  const int t = free_structure ? problem.ParameterBlockTangentSize(structure) : 0;
  Matrix h = Matrix::Zero(t, t);
  std::vector<std::pair<Columns, Matrix>> g;  // per touched camera-side block: G (columns.size × t)
  std::vector<double*> blocks;
  std::vector<Matrix> jacobians;
  std::vector<double*> jacobian_pointers;
  std::vector<double> r;
  for (const ceres::ResidualBlockId id : residuals) {
    problem.GetParameterBlocksForResidualBlock(id, &blocks);
    const int m = problem.GetCostFunctionForResidualBlock(id)->num_residuals();
    jacobians.assign(blocks.size(), Matrix());
    jacobian_pointers.assign(blocks.size(), nullptr);
    for (size_t i = 0; i < blocks.size(); ++i) {
      if (problem.IsParameterBlockConstant(blocks[i])) continue;
      jacobians[i].resize(m, problem.ParameterBlockTangentSize(blocks[i]));
      jacobian_pointers[i] = jacobians[i].data();
    }
    r.assign(m, 0.0);
    double cost = 0.0;
    if (!problem.EvaluateResidualBlock(id, /*apply_loss_function=*/true, &cost, r.data(), jacobian_pointers.data())) {
      return false;
    }
    for (double value : r) kind->squared_sum += value * value;
    kind->residuals += m;
    std::vector<CameraJacobian> camera;
    const Matrix* js = nullptr;
    for (size_t i = 0; i < blocks.size(); ++i) {
      if (jacobian_pointers[i] == nullptr) continue;
      if (blocks[i] == structure) {
        js = &jacobians[i];
        continue;
      }
      const auto it = camera_columns.find(blocks[i]);
      if (it != camera_columns.end()) camera.push_back({it->second, jacobians[i]});
    }
    for (const CameraJacobian& a : camera) {
      for (const CameraJacobian& b : camera) {
        kind->reduced.block(a.columns.offset, b.columns.offset, a.columns.size, b.columns.size) +=
            a.jacobian.transpose() * b.jacobian;
      }
    }
    if (js == nullptr) continue;
    h += js->transpose() * *js;
    for (const CameraJacobian& a : camera) {
      auto it = std::find_if(g.begin(), g.end(), [&](const auto& e) { return e.first.offset == a.columns.offset; });
      if (it == g.end()) it = g.insert(g.end(), {a.columns, Matrix::Zero(a.columns.size, t)});
      it->second += a.jacobian.transpose() * *js;
    }
  }
  if (t == 0) return true;
  kind->structure_dims += t;
  const Matrix h_inverse = PseudoInverse(h);
  for (const auto& [a, ga] : g) {
    const Matrix gh = ga * h_inverse;
    for (const auto& [b, gb] : g) {
      kind->reduced.block(a.offset, b.offset, a.size, b.size) -= gh * gb.transpose();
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
