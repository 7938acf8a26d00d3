# plucker_ceres: the orthonormal line manifold, templated cost functors (points and lines, COLMAP camera
# models), ML line triangulation and the bundle adjuster. Ceres 2.1 (Debian libceres-dev).
find_package(Ceres 2.1 REQUIRED)
file(GLOB PLUCKER_CERES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/ceres/*.cc)
add_library(plucker_ceres ${PLUCKER_CERES_SOURCES})
add_library(plucker::ceres ALIAS plucker_ceres)
set_target_properties(plucker_ceres PROPERTIES EXPORT_NAME ceres)
target_include_directories(plucker_ceres PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(plucker_ceres PUBLIC plucker_core plucker_colmap Ceres::ceres Eigen3::Eigen
                      PRIVATE $<BUILD_INTERFACE:plucker_warnings>)
set_property(GLOBAL APPEND PROPERTY PLUCKER_PLUGIN_LIBRARIES plucker_ceres)
