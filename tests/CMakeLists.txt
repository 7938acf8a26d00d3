find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)
# gmock (for ceres/manifold_test_utils.h): Debian's libgtest-dev ships googlemock's sources but neither
# the library nor its headers, so build it here from those sources.
set(PLUCKER_GMOCK_SOURCE_DIR /usr/src/googletest/googlemock CACHE PATH "googlemock sources (libgtest-dev)")
if(NOT EXISTS ${PLUCKER_GMOCK_SOURCE_DIR}/src/gmock-all.cc)
  message(FATAL_ERROR "googlemock sources not found in ${PLUCKER_GMOCK_SOURCE_DIR}: install libgtest-dev "
                      "(Debian) or set PLUCKER_GMOCK_SOURCE_DIR")
endif()
add_library(plucker_gmock STATIC ${PLUCKER_GMOCK_SOURCE_DIR}/src/gmock-all.cc)
target_include_directories(plucker_gmock SYSTEM PUBLIC ${PLUCKER_GMOCK_SOURCE_DIR}/include PRIVATE ${PLUCKER_GMOCK_SOURCE_DIR})
target_link_libraries(plucker_gmock PUBLIC GTest::gtest)

# One test executable per component folder, tests/<component>/*_test.cc -> bin/<component>_tests
# (core_tests, colmap_tests, ...), in folders that mirror the code: core/ (lib/), one folder per plugin
# (colmap/, model/, ceres/ ...), cli/ (tools/). CTest discovers every TEST and runs each in its own
# process, so tests share no state. Each executable is a unity build of batches of PLUCKER_TEST_UNITY_BATCH files:
# GoogleTest's and Eigen's headers, parsed again for every file, were most of the ~7 s each of the 117
# test files took to compile, and 107 executables took as many links. Two files in one batch share a
# translation unit, so their anonymous namespaces must not define the same name (the compiler names any
# clash). Shared helpers live in support/ and are included as "support/<helper>.h".
# Tests that read the VGG data find it at PLUCKER_SHARED_DIR (top-level CMakeLists.txt) and skip with a message without it.
set(PLUCKER_TEST_UNITY_BATCH 6)
set(PLUCKER_TEST_COMPONENTS core colmap model simulation matching evaluation formats ceres vgg cli)
if(TARGET plucker_opencv)
  list(APPEND PLUCKER_TEST_COMPONENTS opencv)  # plugins/opencv is optional (see its CMakeLists.txt)
endif()
if(TARGET plucker_steps)
  list(APPEND PLUCKER_TEST_COMPONENTS steps)  # plugins/steps; without OpenCV, the map-lines tests are left out below
endif()
foreach(component ${PLUCKER_TEST_COMPONENTS})
  file(GLOB component_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/*_test.cc)
  if(component STREQUAL "steps" AND NOT TARGET plucker_opencv)
    # detection and the cluster tasks need OpenCV (plugins/steps/CMakeLists.txt)
    list(FILTER component_tests EXCLUDE REGEX "/map_lines_(job_|tasks_)?test\\.cc$")
  endif()
  set(test_name ${component}_tests)
  add_executable(${test_name} ${component_tests})
  plucker_unity_build(${test_name} ${PLUCKER_TEST_UNITY_BATCH})
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${test_name} PRIVATE plucker_core ${PLUCKER_PLUGIN_LIBRARIES} plucker_warnings plucker_gmock GTest::gtest_main)
  target_compile_definitions(${test_name} PRIVATE PLUCKER_SHARED_DIR="${PLUCKER_SHARED_DIR}"
                                                  PLUCKER_CLI="$<TARGET_FILE:plucker>"
                                                  PLUCKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The evaluation JSON's test reads the document with nlohmann_json and checks the version in it.
  if(component STREQUAL "evaluation")
    target_link_libraries(${test_name} PRIVATE plucker_version nlohmann_json::nlohmann_json)
  endif()
  # tests/cli/ tests the command line: they may link its library (tools/plucker, plucker_cli).
  if(component STREQUAL "cli")
    target_link_libraries(${test_name} PRIVATE plucker_cli)
    add_dependencies(${test_name} plucker)
  endif()
  if(component STREQUAL "cli")
    # Each runs plucker as a process, some dozens of times (CliHelpTest ~1 min): started early (COST,
    # see tests/python/CMakeLists.txt) they do not end a fresh tree's run alone.
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES COST 10)
  else()
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The fuzzers' seed corpus is what plucker writes (tests/fuzz/make_fuzz_seeds.cc): checked here, in every
# configuration; the harnesses themselves are built by scripts/fuzz.sh (PLUCKER_BUILD_FUZZERS).
add_executable(make_fuzz_seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/make_fuzz_seeds.cc)
target_include_directories(make_fuzz_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(make_fuzz_seeds PRIVATE plucker_core plucker_colmap plucker_model plucker_simulation plucker_formats plucker_evaluation plucker_vgg plucker_warnings)
if(TARGET plucker_opencv)  # the map-lines task seeds (without OpenCV, plugins/steps has no cluster tasks)
  target_link_libraries(make_fuzz_seeds PRIVATE plucker_matching plucker_steps)
  target_compile_definitions(make_fuzz_seeds PRIVATE PLUCKER_FUZZ_SEEDS_WITH_STEPS=1)
endif()
add_test(NAME fuzz_seeds_are_what_plucker_writes
         COMMAND make_fuzz_seeds --check ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)

# The layers (CONTRIBUTING.md): no file of lib/, plugins/ or tools/ includes across a forbidden direction;
# and the checker itself catches a deliberately bad include in a temporary tree. In every configuration.
add_test(NAME layering_test
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.py ${PROJECT_SOURCE_DIR})
add_test(NAME layering_self_test
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.py --self-test)
# The style: every C++ file as clang-format 14 formats it (.clang-format); skipped without clang-format-14.
add_test(NAME format_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format_test PROPERTIES SKIP_RETURN_CODE 77 COST 100)  # COST: see tests/python

# Instrumented builds (PLUCKER_SANITIZE) skip the tests below: they build an outside project with its
# own flags against these libraries (the downstream project; the Python package, whose extension an
# uninstrumented interpreter cannot load) or run other programs (the tutorial: colmap, Python).
if(PLUCKER_SANITIZE)
  return()
endif()

# The outputs of run, refine, evaluate and map-lines, byte for byte against tests/golden/outputs.sha256
# (GCC's rounding: not in the sanitizer build above).
add_test(NAME golden_outputs_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_outputs.sh $<TARGET_FILE:plucker> ${PROJECT_SOURCE_DIR}
                 ${PLUCKER_SHARED_DIR})
set_tests_properties(golden_outputs_test PROPERTIES TIMEOUT 600 COST 100)

# The Python package: pip install . into a fresh venv, then pytest (tests/python/).
add_subdirectory(python)

# The plug-in use: build a small outside project against the installed package (see tests/downstream/).
if(TARGET plucker_ceres)
  add_test(NAME downstream_package_test
           COMMAND ${CMAKE_COMMAND} -DPLUCKER_BUILD_DIR=${CMAKE_BINARY_DIR}
                   -DPLUCKER_DOWNSTREAM_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/downstream
                   -DPLUCKER_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream_package_test
                   -DPLUCKER_GENERATOR=${CMAKE_GENERATOR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream_test.cmake)
  set_tests_properties(downstream_package_test PROPERTIES TIMEOUT 600)
endif()

# An incompatible version request is refused when a downstream project configures (see tests/downstream/).
add_test(NAME downstream_version_check
         COMMAND ${CMAKE_COMMAND} -DPLUCKER_BUILD_DIR=${CMAKE_BINARY_DIR}
                 -DPLUCKER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/downstream/version_check
                 -DPLUCKER_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream_version_check
                 -DPLUCKER_GENERATOR=${CMAKE_GENERATOR} -DPLUCKER_VERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_version_check.cmake)
set_tests_properties(downstream_version_check PROPERTIES TIMEOUT 300)

# docs/tutorial.md: every ```sh block runs, in order, on the VGG house (skipped without it or colmap).
if(TARGET plucker_steps AND TARGET plucker_opencv)
  add_test(NAME tutorial_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_tutorial.sh ${PROJECT_SOURCE_DIR}/docs/tutorial.md
                   ${CMAKE_BINARY_DIR}/bin ${PLUCKER_SHARED_DIR}/data/vgg/model_house)
  set_tests_properties(tutorial_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 200)
endif()
