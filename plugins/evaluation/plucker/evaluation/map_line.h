#pragma once

#include <Eigen/Core>

#include "plucker/geometry/plucker_line.h"

namespace plucker {
namespace evaluation {

// A 3D line of a line map as association and coverage see it: the infinite line (unit Plücker
// coordinates (m; d), plucker/geometry/plucker_line.h) and the segment p1–p2 on it that was
// reconstructed. Same frame and units for every line of a map; no ids (callers keep them by index).
struct MapLine {
  PluckerLine line;
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();
};

}  // namespace evaluation
}  // namespace plucker
