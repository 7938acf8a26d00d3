#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace plucker {

// Fixed-size Eigen types used across the core. Fixed sizes keep the hot paths allocation-free.
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix34d = Eigen::Matrix<double, 3, 4>;
using Matrix36d = Eigen::Matrix<double, 3, 6>;

}  // namespace plucker
