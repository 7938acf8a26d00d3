# The core: Eigen only, no I/O. One source file per concept; new files are picked up by the glob.
file(GLOB_RECURSE PLUCKER_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/*.cc)
add_library(plucker_core ${PLUCKER_CORE_SOURCES})
add_library(plucker::core ALIAS plucker_core)
plucker_unity_build(plucker_core)
# The longest file to compile (OPTa's closed-form candidate polynomials) stays alone, so that it runs
# beside a batch instead of lengthening one.
set_source_files_properties(plucker/triangulation/line_opta_candidates.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(plucker_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
find_package(Threads REQUIRED)  # base/parallel_for
target_link_libraries(plucker_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE $<BUILD_INTERFACE:plucker_warnings>)
