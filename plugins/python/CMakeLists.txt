# The Python package `plucker` (nanobind): the extension module plucker._ext over plucker_core, _colmap,
# _pipeline and _ceres, plus the pure-Python part in plucker/ (pycolmap interop). Built only with
# -DPLUCKER_PYTHON=ON, which `pip install .` sets (pyproject.toml, scikit-build-core); without it this
# folder asks for nothing, so the C++ build and the installed CMake package need no Python at all.
#
# In a CMake build tree the package is assembled in build/python/plucker (import it with
# PYTHONPATH=build/python); `cmake --install` does not install it — only the wheel does (SKBUILD).
if(NOT PLUCKER_PYTHON)
  return()
endif()
if(NOT TARGET plucker_ceres)
  message(FATAL_ERROR "PLUCKER_PYTHON needs plugins/ceres (Ceres 2.1): the module binds ml lines and refine")
endif()

find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
if(NOT nanobind_DIR AND NOT nanobind_ROOT)
  # Outside pip (which puts nanobind on CMAKE_PREFIX_PATH): ask the interpreter where nanobind lives.
  execute_process(COMMAND ${Python_EXECUTABLE} -m nanobind --cmake_dir OUTPUT_VARIABLE nanobind_ROOT
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE nanobind_found)
  if(NOT nanobind_found EQUAL 0)
    message(FATAL_ERROR "PLUCKER_PYTHON: nanobind not found for ${Python_EXECUTABLE} (pip install nanobind)")
  endif()
endif()
find_package(nanobind CONFIG REQUIRED)
find_package(Threads REQUIRED)

set(PLUCKER_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/plucker)
file(GLOB PLUCKER_PYTHON_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cc)
# Line detection needs plugins/opencv (OpenCV with contrib); without it plucker.detect_lines is absent.
if(NOT TARGET plucker_opencv)
  list(REMOVE_ITEM PLUCKER_PYTHON_BINDINGS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/bind_detection.cc)
endif()
# Line mapping needs plugins/steps (OpenCV with contrib, and Ceres); without it plucker.map_lines is absent.
if(NOT TARGET plucker_opencv)
  list(REMOVE_ITEM PLUCKER_PYTHON_BINDINGS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/bind_mapping.cc
       ${CMAKE_CURRENT_SOURCE_DIR}/bindings/bind_distributed.cc)
endif()
# NOMINSIZE: the batch loops live in the bindings, so they get -O3 like the libraries, not -Os.
nanobind_add_module(_ext NB_STATIC NOMINSIZE ${PLUCKER_PYTHON_BINDINGS})
target_include_directories(_ext PRIVATE ${PROJECT_SOURCE_DIR})
if(TARGET plucker_opencv)
  target_link_libraries(_ext PRIVATE plucker_opencv)
  target_compile_definitions(_ext PRIVATE PLUCKER_PYTHON_WITH_OPENCV=1)
endif()
if(TARGET plucker_opencv)
  target_compile_definitions(_ext PRIVATE PLUCKER_PYTHON_WITH_MAPPING=1)
endif()
target_link_libraries(_ext PRIVATE plucker_steps plucker_core plucker_colmap plucker_model plucker_simulation plucker_formats plucker_evaluation plucker_vgg plucker_ceres plucker_version
                                   Threads::Threads plucker_warnings)
# The module's symbol table: only PyInit__ext, not the static libraries' (no clash with pycolmap's).
target_link_options(_ext PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(_ext PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PLUCKER_PYTHON_PACKAGE_DIR})
# nanobind's headers as system headers: our warnings (-Wshadow ...) are for our code.
target_include_directories(_ext SYSTEM PRIVATE ${nanobind_DIR}/../include)

# The pure-Python files next to the module in the build tree.
file(GLOB PLUCKER_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/plucker/py.typed)
set(PLUCKER_PYTHON_COPIES)
foreach(source ${PLUCKER_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${PLUCKER_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${PLUCKER_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${source})
  list(APPEND PLUCKER_PYTHON_COPIES ${PLUCKER_PYTHON_PACKAGE_DIR}/${name})
endforeach()

# Type stubs from the compiled module (nanobind's stubgen), so that editors complete plucker._ext.
nanobind_add_stub(_ext_stub MODULE plucker._ext OUTPUT ${PLUCKER_PYTHON_PACKAGE_DIR}/_ext.pyi
                  PYTHON_PATH ${CMAKE_BINARY_DIR}/python DEPENDS _ext ${PLUCKER_PYTHON_COPIES})
# `cmake --build build --target plucker_python` builds the whole package (what pip builds).
add_custom_target(plucker_python ALL DEPENDS _ext _ext_stub ${PLUCKER_PYTHON_COPIES})

if(SKBUILD)
  # The wheel: scikit-build-core copies plucker/*.py itself (wheel.packages); add the module and stubs.
  install(TARGETS _ext LIBRARY DESTINATION plucker COMPONENT python)
  install(FILES ${PLUCKER_PYTHON_PACKAGE_DIR}/_ext.pyi DESTINATION plucker COMPONENT python)
endif()
