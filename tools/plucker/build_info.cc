#include "build_info.h"

#include <ceres/version.h>
#include <Eigen/Core>

#ifdef PLUCKER_HAVE_OPENCV
#include <opencv2/core/version.hpp>
#endif

#include "plucker/version.h"

namespace plucker::cli {

std::string BuildInfo() {
  std::string info = "plucker " PLUCKER_VERSION_STRING "\nbuilt against:\n";
  info += "  Ceres " CERES_VERSION_STRING "\n";
  info += "  Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
          std::to_string(EIGEN_MINOR_VERSION) + "\n";
#ifdef PLUCKER_HAVE_OPENCV
  info += "  OpenCV " CV_VERSION;
#else
  info += "  OpenCV: none (plugins/opencv not built; plucker overlay is unavailable)";
#endif
  return info;
}

}  // namespace plucker::cli
