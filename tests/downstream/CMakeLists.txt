# A stand-in for someone else's SfM pipeline: built against an *installed* plucker
# (tests/downstream/run_downstream_test.cmake installs it into a temporary prefix first).
cmake_minimum_required(VERSION 3.16)
project(plucker_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(plucker 0.2 REQUIRED COMPONENTS core colmap model simulation vgg ceres OPTIONAL_COMPONENTS opencv)
# Its own Ceres problem with plucker's line block and functors (main.cc).
add_executable(downstream main.cc)
target_link_libraries(downstream PRIVATE plucker::ceres)
# Its own model tooling: plucker's simulator (simulation), model I/O, and the VGG import (vgg).
add_executable(downstream_models models.cc)
target_link_libraries(downstream_models PRIVATE plucker::simulation plucker::model plucker::vgg)
# When plucker was built with OpenCV, its imported target (and the config's find_dependency(OpenCV))
# must resolve too.
if(TARGET plucker::opencv)
  target_link_libraries(downstream_models PRIVATE plucker::opencv)
endif()
