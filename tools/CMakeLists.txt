file(GLOB PLUCKER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/*.cc)
add_executable(plucker ${PLUCKER_CLI_SOURCES})
target_link_libraries(plucker PRIVATE plucker_core ${PLUCKER_PLUGIN_LIBRARIES} plucker_warnings)

if(PLUCKER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB PLUCKER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
  add_executable(plucker_bench ${PLUCKER_BENCH_SOURCES})
  target_link_libraries(plucker_bench PRIVATE plucker_core ${PLUCKER_PLUGIN_LIBRARIES} plucker_warnings benchmark::benchmark)
endif()

# One-shot bundle adjustment benchmarks (COLMAP comparison, scale run); see tools/bench/ba/.
if(TARGET plucker_ceres)
  add_executable(plucker_ba_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/ba/plucker_ba_bench.cc)
  target_link_libraries(plucker_ba_bench PRIVATE plucker_core ${PLUCKER_PLUGIN_LIBRARIES} plucker_warnings)
endif()
