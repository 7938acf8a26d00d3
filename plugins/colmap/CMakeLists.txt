# plucker_colmap: COLMAP sparse models (cameras, images, points3D in text and binary) plus plucker's
# line files (lines2D.txt, lines3D.txt). Eigen, the standard library and plucker_core only.
file(GLOB PLUCKER_COLMAP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/colmap/*.cc)
add_library(plucker_colmap ${PLUCKER_COLMAP_SOURCES})
add_library(plucker::colmap ALIAS plucker_colmap)
target_include_directories(plucker_colmap PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(plucker_colmap PUBLIC plucker_core Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:plucker_warnings>)
set_property(GLOBAL APPEND PROPERTY PLUCKER_PLUGIN_LIBRARIES plucker_colmap)
