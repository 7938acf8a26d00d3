# Images: reading them and drawing overlays of a model on them (OpenCV from Debian's libopencv-dev).
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(NOT OpenCV_FOUND)
  message(WARNING "OpenCV not found: plugins/opencv (plucker overlay) is not built. Run scripts/setup.sh.")
  return()
endif()
plucker_add_plugin(opencv LINK plucker_colmap ${OpenCV_LIBS})
target_include_directories(plucker_opencv SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(plucker_opencv PUBLIC PLUCKER_HAVE_OPENCV=1)
