# The Oxford VGG multiview data format: reader, line report, and import into plucker model directories.
file(GLOB PLUCKER_VGG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/vgg/*.cc)
add_library(plucker_vgg ${PLUCKER_VGG_SOURCES})
add_library(plucker::vgg ALIAS plucker_vgg)
target_include_directories(plucker_vgg PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(plucker_vgg PUBLIC plucker_core plucker_colmap PRIVATE plucker_warnings)
set_property(GLOBAL APPEND PROPERTY PLUCKER_PLUGIN_LIBRARIES plucker_vgg)
