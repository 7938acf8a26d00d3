# One folder per concept or outside dependency. Each plugin library appends itself to the global property
# PLUCKER_PLUGIN_LIBRARIES so that the tests and tools link it.

# plucker_add_plugin(<name> LINK <public dependencies>...): the library plucker_<name> (alias
# plucker::<name>, exported as <name>) from the calling folder's plucker/<name>/**/*.cc, with headers
# included as "plucker/<name>/...", linked by the tools and the tests.
function(plucker_add_plugin name)
  cmake_parse_arguments(ARG "" "" "LINK" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/${name}/*.cc)
  add_library(plucker_${name} ${sources})
  add_library(plucker::${name} ALIAS plucker_${name})
  set_target_properties(plucker_${name} PROPERTIES EXPORT_NAME ${name})
  plucker_unity_build(plucker_${name})
  target_include_directories(plucker_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(plucker_${name} PUBLIC ${ARG_LINK} PRIVATE $<BUILD_INTERFACE:plucker_warnings>)
  set_property(GLOBAL APPEND PROPERTY PLUCKER_PLUGIN_LIBRARIES plucker_${name})
endfunction()

file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
# python last: it binds whichever of the others were built.
list(REMOVE_ITEM plugin_dirs ${CMAKE_CURRENT_SOURCE_DIR}/python)
list(APPEND plugin_dirs ${CMAKE_CURRENT_SOURCE_DIR}/python)
foreach(dir ${plugin_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
