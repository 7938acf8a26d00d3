# `cmake --install` support: the libraries, their headers and a CMake package config, so that another
# project can `find_package(plucker)` and link the imported targets plucker::core, plucker::colmap and
# (when Ceres was found) plucker::ceres.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PLUCKER_INSTALL_TARGETS plucker_core plucker_colmap)
set_target_properties(plucker_core PROPERTIES EXPORT_NAME core)
set_target_properties(plucker_colmap PROPERTIES EXPORT_NAME colmap)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/plucker DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugins/colmap/plucker DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
if(TARGET plucker_ceres)
  list(APPEND PLUCKER_INSTALL_TARGETS plucker_ceres)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugins/ceres/plucker DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h")
  set(PLUCKER_WITH_CERES ON)
else()
  set(PLUCKER_WITH_CERES OFF)
endif()

install(TARGETS ${PLUCKER_INSTALL_TARGETS} EXPORT plucker-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(PLUCKER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/plucker)
install(EXPORT plucker-targets NAMESPACE plucker:: DESTINATION ${PLUCKER_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/plucker-config.cmake.in
                              ${PROJECT_BINARY_DIR}/plucker-config.cmake INSTALL_DESTINATION ${PLUCKER_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/plucker-config-version.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/plucker-config.cmake ${PROJECT_BINARY_DIR}/plucker-config-version.cmake
        DESTINATION ${PLUCKER_CMAKE_DIR})
