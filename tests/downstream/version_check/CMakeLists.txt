# A downstream project asking for the plucker version given by -DREQUESTED_VERSION: configuring succeeds
# only when the installed package is compatible (same major and minor version while the major is 0;
# see cmake/PluckerInstall.cmake). Driven by run_version_check.cmake.
cmake_minimum_required(VERSION 3.16)
project(plucker_version_check LANGUAGES CXX)
find_package(plucker ${REQUESTED_VERSION} REQUIRED COMPONENTS core)
message(STATUS "found plucker ${plucker_VERSION}")
