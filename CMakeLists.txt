cmake_minimum_required(VERSION 3.16)
project(plucker VERSION 0.2.0 LANGUAGES CXX)

# Release by default: the numbers in docs/results.md are measured on Release builds.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON CACHE BOOL "Write compile_commands.json (clangd, clang-tidy)")

find_program(PLUCKER_CCACHE ccache)
if(PLUCKER_CCACHE)
  # Paths below the source tree are hashed relative to it (CCACHE_BASEDIR), so that every build of a
  # clone, wherever it lies (build/, the Python wheel's build-python/, the sanitizer build), and every
  # other clone share the compiled objects. ccache also hashes the locale (LANG, LC_ALL, LC_CTYPE,
  # LC_MESSAGES: they change the compiler's messages), and pip's Python, started without a locale,
  # sets LC_CTYPE=C.UTF-8 for its children (PEP 538): a fresh machine's wheel build then missed every
  # object the C++ build had just compiled. Every compile gets one locale.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} LANG=C.UTF-8
                                  LC_ALL=C.UTF-8 LC_CTYPE=C.UTF-8 LC_MESSAGES=C.UTF-8 ${PLUCKER_CCACHE})
endif()

option(PLUCKER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PLUCKER_BUILD_BENCHMARKS "Build plucker_bench (Google Benchmark) and the one-shot benchmarks" ON)
# The sanitizer configuration (scripts/fuzz.sh: clang, ASan + UBSan, build-fuzz/): the libFuzzer
# harnesses of tests/fuzz/, and no tests that build outside projects against the instrumented libraries.
option(PLUCKER_BUILD_FUZZERS "Build the libFuzzer harnesses (tests/fuzz; clang only)" OFF)
option(PLUCKER_SANITIZE "The build is instrumented with sanitizers (set by scripts/fuzz.sh)" OFF)
# The Python package (plugins/python; nanobind). `pip install .` turns it on; the C++ build needs no Python.
option(PLUCKER_PYTHON "Build the Python module plucker._ext (needs Python 3 and nanobind)" OFF)

# Warnings for our own targets only (Eigen and Ceres headers are system headers).
add_library(plucker_warnings INTERFACE)
target_compile_options(plucker_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The one place the version is defined is project() above; code reads it from the generated
# plucker/version.h (PLUCKER_VERSION_STRING ...), linked through plucker_version.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/plucker/version.h @ONLY)
add_library(plucker_version INTERFACE)
target_include_directories(plucker_version INTERFACE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)

# The shared data folder (VGG sets) read by some tests and benchmarks, which skip with a message without it.
set(PLUCKER_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Location of the shared data folder")

include(cmake/PluckerUnity.cmake)
add_subdirectory(lib)
add_subdirectory(plugins)
get_property(PLUCKER_PLUGIN_LIBRARIES GLOBAL PROPERTY PLUCKER_PLUGIN_LIBRARIES)
add_subdirectory(tools)
include(cmake/PluckerInstall.cmake)

if(PLUCKER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLUCKER_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
