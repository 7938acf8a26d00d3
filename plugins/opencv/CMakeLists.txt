# Images: reading them and drawing overlays of a model on them (OpenCV from Debian's libopencv-dev).
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(NOT OpenCV_FOUND)
  message(WARNING "OpenCV not found: plugins/opencv (plucker overlay) is not built. Run scripts/setup.sh.")
  return()
endif()
file(GLOB PLUCKER_OPENCV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plucker/opencv/*.cc)
add_library(plucker_opencv ${PLUCKER_OPENCV_SOURCES})
add_library(plucker::opencv ALIAS plucker_opencv)
target_include_directories(plucker_opencv PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_include_directories(plucker_opencv SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(plucker_opencv PUBLIC plucker_colmap ${OpenCV_LIBS} PRIVATE plucker_warnings)
target_compile_definitions(plucker_opencv PUBLIC PLUCKER_HAVE_OPENCV=1)
set_property(GLOBAL APPEND PROPERTY PLUCKER_PLUGIN_LIBRARIES plucker_opencv)
