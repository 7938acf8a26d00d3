#pragma once

#include <string>

namespace plucker::cli {

// What `plucker --version` prints: "plucker X.Y.Z" (project(plucker VERSION ...) in the top-level
// CMakeLists.txt, through the generated plucker/version.h), then one line per library it was built
// against, read from the libraries' own version macros (CERES_VERSION_STRING, EIGEN_*_VERSION,
// CV_VERSION), so they are the headers actually compiled in. No final newline.
std::string BuildInfo();

}  // namespace plucker::cli
