# `cmake --install` support: every library that was built (plucker::core and each plugin under plugins/:
# colmap, model, simulation, matching, evaluation, formats, vgg, and ceres / opencv / steps when their
# dependencies were found), their headers, and a CMake
# package config, so that another project can `find_package(plucker)` and link the imported targets.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(plucker_core PROPERTIES EXPORT_NAME core)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/plucker DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
set(PLUCKER_INSTALL_TARGETS plucker_core)
set(PLUCKER_INSTALLED_COMPONENTS core)
foreach(plugin ${PLUCKER_PLUGIN_LIBRARIES})
  string(REGEX REPLACE "^plucker_" "" name ${plugin})
  list(APPEND PLUCKER_INSTALL_TARGETS ${plugin})
  list(APPEND PLUCKER_INSTALLED_COMPONENTS ${name})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugins/${name}/plucker DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h")
endforeach()
# The config file re-finds the dependencies of what was built.
set(PLUCKER_WITH_CERES OFF)
set(PLUCKER_WITH_OPENCV OFF)
if(TARGET plucker_ceres)
  set(PLUCKER_WITH_CERES ON)
endif()
if(TARGET plucker_opencv)
  set(PLUCKER_WITH_OPENCV ON)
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
