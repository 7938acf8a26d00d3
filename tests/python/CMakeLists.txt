# python_package_test: builds the Python package with `pip install .` into a fresh virtual environment
# and runs the pytest suite of this folder (run_python_tests.sh says how). Registered whether or not a
# Python 3 is found: without one (or without venv / pip / PyPI) the script prints why and CTest reports
# the test as skipped. Only this test looks for Python; the C++ build does not.
find_package(Python3 3.9 QUIET COMPONENTS Interpreter)
if(NOT Python3_FOUND)
  message(STATUS "python_package_test will skip: no Python 3.9+ interpreter found")
endif()
add_test(NAME python_package_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_python_tests.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 "${Python3_EXECUTABLE}" $<TARGET_FILE:plucker> ${CMAKE_CXX_COMPILER} ${PLUCKER_SHARED_DIR})
# COST: CTest starts the costliest tests first. A fresh build tree has no timings of earlier runs
# (Testing/Temporary/CTestCostData.txt), and this test (~3 min, one process) would otherwise start last
# and run alone at the end, as it did in a cold CI run: 339 s for 526 s of tests on 2 slots.
set_tests_properties(python_package_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 2400 COST 1000)
