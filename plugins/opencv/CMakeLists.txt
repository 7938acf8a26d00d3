# Images: line segment detection with LBD descriptors (detect-lines) and overlays of a model on its
# images. OpenCV 4.6 from Debian: libopencv-dev, and libopencv-contrib-dev for ximgproc (FLD,
# EdgeDrawing) and line_descriptor (LBD).
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs ximgproc line_descriptor)
if(NOT OpenCV_FOUND)
  message(WARNING "OpenCV (with contrib's ximgproc and line_descriptor) not found: plugins/opencv "
                  "(plucker detect-lines, overlay) is not built. Run scripts/setup.sh.")
  return()
endif()
plucker_add_plugin(opencv LINK plucker_colmap plucker_model ${OpenCV_LIBS})
target_include_directories(plucker_opencv SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(plucker_opencv PUBLIC PLUCKER_HAVE_OPENCV=1)
