# plucker_mapping: line maps from a posed model — the orchestration behind `plucker map-lines`
# (match → triangulate → refine → drop outliers → retriangulate, and with detection in front of it).
# It joins plugins that do not depend on each other: pipeline (matching, Eigen only), ceres (ml
# triangulation, bundle adjustment) and, for detection, opencv; so it is a plugin of its own rather
# than a part of any of them, and the CLI (and later Python) call it instead of repeating the steps.
if(NOT TARGET Ceres::ceres)
  find_package(Ceres 2.1 QUIET)
endif()
if(NOT Ceres_FOUND AND NOT TARGET Ceres::ceres)
  message(WARNING "Ceres not found: plugins/mapping (plucker map-lines) is not built. Run scripts/setup.sh.")
  return()
endif()
plucker_add_plugin(mapping LINK plucker_pipeline plucker_ceres plucker_colmap plucker_core)
