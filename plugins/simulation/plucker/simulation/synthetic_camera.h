#pragma once

#include <Eigen/Core>
#include <vector>

#include "plucker/colmap/scene/image.h"

namespace plucker {
namespace simulation {

// Building blocks of synthetic models (model_simulation.h, and plugins/ceres' test scenes).

// cam_from_world of a camera at `center` looking at `target`, COLMAP's axes (x right, y down,
// z forward), rolled so that the image's up direction is as close to `up` as possible.
colmap::Rigid3d LookAtPose(const Eigen::Vector3d& center, const Eigen::Vector3d& target,
                           const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

// Plausible parameters for any of the 11 COLMAP models: focal `focal`, principal point at the image
// centre, mild distortion (so that undistortion is exercised but well within the models' validity).
std::vector<double> DefaultCameraParams(int model_id, double focal, double width, double height);

}  // namespace simulation
}  // namespace plucker
