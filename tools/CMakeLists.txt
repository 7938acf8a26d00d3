# The `plucker` command line: main.cc over the static library plucker_cli (the subcommands, their
# shared option groups and the evaluation JSON), which the tests in tests/cli/ also link.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB PLUCKER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/*.cc)
list(REMOVE_ITEM PLUCKER_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plucker/main.cc)
add_library(plucker_cli STATIC ${PLUCKER_CLI_SOURCES})
# CLI11 2.1 is header-only and costs ~10 s of the ~15 s each of these files takes to compile alone: in
# batches of 8 (4 units, both cores busy) it is parsed 4 times instead of 29.
plucker_unity_build(plucker_cli 8)
# Tests include its headers as "tools/plucker/<name>.h".
target_include_directories(plucker_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(plucker_cli PUBLIC plucker_core ${PLUCKER_PLUGIN_LIBRARIES} plucker_version CLI11::CLI11
                                         nlohmann_json::nlohmann_json PRIVATE plucker_warnings)
add_executable(plucker ${CMAKE_CURRENT_SOURCE_DIR}/plucker/main.cc)
target_link_libraries(plucker PRIVATE plucker_cli plucker_warnings)

if(PLUCKER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB PLUCKER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
  add_executable(plucker_bench ${PLUCKER_BENCH_SOURCES})
  target_link_libraries(plucker_bench PRIVATE plucker_core ${PLUCKER_PLUGIN_LIBRARIES} plucker_warnings benchmark::benchmark)
  # bench_detection.cc reads the VGG house from there (and skips without it).
  target_compile_definitions(plucker_bench PRIVATE PLUCKER_SHARED_DIR="${PLUCKER_SHARED_DIR}")
endif()

# Line triangulation with collinear camera centres: recovery with noise (table in docs/cli.md, "Reliability").
if(TARGET plucker_ceres AND PLUCKER_BUILD_BENCHMARKS)
  add_executable(plucker_collinear_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/collinear/plucker_collinear_bench.cc)
  target_link_libraries(plucker_collinear_bench PRIVATE plucker_core ${PLUCKER_PLUGIN_LIBRARIES} plucker_warnings)
endif()

# One-shot bundle adjustment benchmarks (COLMAP comparison, scale run); see tools/bench/ba/.
if(TARGET plucker_ceres AND PLUCKER_BUILD_BENCHMARKS)
  add_executable(plucker_ba_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/ba/plucker_ba_bench.cc)
  target_link_libraries(plucker_ba_bench PRIVATE plucker_core ${PLUCKER_PLUGIN_LIBRARIES} plucker_warnings)
  # pycolmap_ba.py is found beside the sources.
  target_compile_definitions(plucker_ba_bench PRIVATE PLUCKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Line mapping benchmarks (VGG house end to end vs COLMAP's SIFT, rule ablation); see tools/bench/lines/.
if(TARGET plucker_steps AND TARGET plucker_opencv AND PLUCKER_BUILD_BENCHMARKS)
  add_executable(plucker_line_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/lines/plucker_line_bench.cc
                                  ${CMAKE_CURRENT_SOURCE_DIR}/bench/lines/house_run.cc
                                  ${CMAKE_CURRENT_SOURCE_DIR}/bench/lines/house_listings.cc)
  target_link_libraries(plucker_line_bench PRIVATE plucker_core ${PLUCKER_PLUGIN_LIBRARIES} plucker_warnings)
  target_compile_definitions(plucker_line_bench PRIVATE PLUCKER_SHARED_DIR="${PLUCKER_SHARED_DIR}")
endif()
