# CTest driver (cmake -P): install plucker into a temporary prefix and configure
# tests/downstream/version_check against it asking for (a) the built version, which must be accepted,
# and (b) the next major version, which must be refused at configure time with CMake's version message.
foreach(var PLUCKER_BUILD_DIR PLUCKER_SOURCE PLUCKER_WORK_DIR PLUCKER_GENERATOR PLUCKER_VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${PLUCKER_WORK_DIR})
set(prefix ${PLUCKER_WORK_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${PLUCKER_BUILD_DIR} --prefix ${prefix} OUTPUT_QUIET
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${result})")
endif()

function(configure_asking_for version out_result out_output)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${PLUCKER_SOURCE} -B ${PLUCKER_WORK_DIR}/build-${version}
                          -G ${PLUCKER_GENERATOR} -DCMAKE_PREFIX_PATH=${prefix} -DREQUESTED_VERSION=${version}
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  set(${out_result} ${result} PARENT_SCOPE)
  set(${out_output} "${output}" PARENT_SCOPE)
endfunction()

string(REGEX MATCH "^[0-9]+\\.[0-9]+" same ${PLUCKER_VERSION})
configure_asking_for(${same} result output)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "asking for plucker ${same} (the installed version ${PLUCKER_VERSION}) was refused:\n${output}")
endif()

string(REGEX MATCH "^[0-9]+" major ${PLUCKER_VERSION})
math(EXPR next_major "${major} + 1")
configure_asking_for(${next_major}.0 result output)
if(result EQUAL 0)
  message(FATAL_ERROR "asking for plucker ${next_major}.0 was accepted by the installed ${PLUCKER_VERSION}:\n${output}")
endif()
if(NOT output MATCHES "not compatible|version: ${PLUCKER_VERSION}")
  message(FATAL_ERROR "asking for plucker ${next_major}.0 failed, but not with CMake's version message:\n${output}")
endif()
message(STATUS "plucker ${PLUCKER_VERSION}: ${same} accepted, ${next_major}.0 refused at configure time")
