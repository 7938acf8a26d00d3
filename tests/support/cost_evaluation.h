#pragma once

// Evaluates a 2-residual Ceres cost function with its Jacobians, one row-major 2 × size block per
// parameter block (the cost functors' tests compare them with independent derivatives).
#include <ceres/cost_function.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace plucker::testing {

inline std::vector<std::vector<double>> EvaluateWithJacobians(const ceres::CostFunction& cost,
                                                              const std::vector<const double*>& blocks,
                                                              Eigen::Vector2d* residuals) {
  std::vector<std::vector<double>> jacobians;
  std::vector<double*> pointers;
  for (const int32_t size : cost.parameter_block_sizes()) jacobians.emplace_back(2 * size);
  for (auto& j : jacobians) pointers.push_back(j.data());
  EXPECT_TRUE(cost.Evaluate(blocks.data(), residuals->data(), pointers.data()));
  return jacobians;
}

}  // namespace plucker::testing
