# A stand-in for someone else's SfM pipeline: built against an *installed* plucker
# (tests/downstream/run_downstream_test.cmake installs it into a temporary prefix first).
cmake_minimum_required(VERSION 3.16)
project(plucker_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(plucker 0.1 REQUIRED)
add_executable(downstream main.cc)
target_link_libraries(downstream PRIVATE plucker::ceres)
