# Reader for the Oxford VGG multiview data format (standard library and Eigen only).
file(GLOB PLUCKER_VGG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/vgg/*.cc)
add_library(plucker_vgg ${PLUCKER_VGG_SOURCES})
add_library(plucker::vgg ALIAS plucker_vgg)
target_include_directories(plucker_vgg PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(plucker_vgg PUBLIC plucker_core PRIVATE plucker_warnings)
set_property(GLOBAL APPEND PROPERTY PLUCKER_PLUGIN_LIBRARIES plucker_vgg)
