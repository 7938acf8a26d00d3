# libFuzzer harnesses, one per reader: tests/fuzz/<name>_fuzzer.cc -> bin/<name>_fuzzer, seeds in
# tests/fuzz/corpus/<name>/. Built only in the sanitizer configuration (scripts/fuzz.sh), where
# CMAKE_CXX_FLAGS instrument everything with ASan + UBSan; coverage (-fsanitize=fuzzer-no-link) is added
# below to the libraries the harnesses read through; the harnesses add libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PLUCKER_BUILD_FUZZERS needs clang (libFuzzer); run scripts/fuzz.sh")
endif()
# libFuzzer's coverage instrumentation (inline counters, comparison hooks) for the code the harnesses
# exercise: the readers (colmap, formats, vgg, evaluation's surfaces, opencv's image headers) and the
# cluster tasks (steps, matching); scripts/fuzz.sh leaves it out of everything else.
foreach(library plucker_colmap plucker_formats plucker_vgg plucker_evaluation plucker_opencv plucker_steps
                plucker_matching)
  if(TARGET ${library})
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endforeach()
file(GLOB PLUCKER_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cc)
foreach(source ${PLUCKER_FUZZERS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE plucker_core plucker_colmap plucker_model plucker_simulation plucker_formats plucker_evaluation plucker_vgg plucker_warnings)
  if(name STREQUAL "image_header_fuzzer")
    if(NOT TARGET plucker_opencv)
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)  # plugins/opencv is not built
      continue()
    endif()
    target_link_libraries(${name} PRIVATE plucker_opencv)
  endif()
  if(name STREQUAL "map_lines_task_fuzzer")
    if(NOT TARGET plucker_opencv)
      set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)  # the cluster tasks need OpenCV
      continue()
    endif()
    target_link_libraries(${name} PRIVATE plucker_matching plucker_steps)
  endif()
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
