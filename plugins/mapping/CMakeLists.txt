# plucker_mapping: line maps from a posed model and its images — the orchestration behind
# `plucker map-lines` (and `plucker run --images`): detect → match → triangulate → refine → drop
# outliers → retriangulate. It joins plugins that do not depend on each other — opencv (detection),
# pipeline (matching, Eigen only) and ceres (ml triangulation, bundle adjustment) — so it is a plugin of
# its own rather than part of one of them, and the CLI (and later Python) call it instead of repeating
# the steps. Built when both Ceres and OpenCV (with contrib's ximgproc and line_descriptor) are found;
# the same test as plugins/ceres and plugins/opencv, which CMake configures after this folder.
find_package(Ceres 2.1 QUIET)
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs ximgproc line_descriptor)
if(NOT Ceres_FOUND OR NOT OpenCV_FOUND)
  message(WARNING "Ceres or OpenCV (with contrib) not found: plugins/mapping (plucker map-lines) is not built. "
                  "Run scripts/setup.sh.")
  return()
endif()
plucker_add_plugin(mapping LINK plucker_opencv plucker_pipeline plucker_ceres plucker_colmap plucker_core)
target_compile_definitions(plucker_mapping PUBLIC PLUCKER_HAVE_MAPPING=1)
