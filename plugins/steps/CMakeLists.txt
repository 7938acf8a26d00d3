# plucker_steps: the pipeline's steps as library calls — options in, a report out, progress through a
# callback, nothing printed. The command line (tools/plucker), the Python package and the Dask runner
# are thin over it. It joins plugins that do not depend on each other (matching, model, evaluation,
# ceres for ml and the bundle adjustment, opencv for detection), so it is configured after them (the
# folders are added in alphabetical order). Without OpenCV (with contrib) it is built without line
# detection: map_lines.cc and the cluster tasks (map_lines_job.cc, map_lines_tasks.cc) are left out and Run refuses --images.
if(NOT TARGET plucker_ceres)
  message(FATAL_ERROR "plugins/steps needs plugins/ceres")
endif()
plucker_add_plugin(steps LINK plucker_matching plucker_model plucker_evaluation plucker_formats plucker_ceres plucker_colmap
                   plucker_core)
if(TARGET plucker_opencv)
  target_link_libraries(plucker_steps PUBLIC plucker_opencv)
else()
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/plucker/steps/map_lines.cc
                              ${CMAKE_CURRENT_SOURCE_DIR}/plucker/steps/map_lines_job.cc
                              ${CMAKE_CURRENT_SOURCE_DIR}/plucker/steps/map_lines_tasks.cc PROPERTIES HEADER_FILE_ONLY ON)
endif()
# The cluster tasks name the plucker version that wrote them (map_lines_tasks.cc).
target_link_libraries(plucker_steps PRIVATE $<BUILD_INTERFACE:plucker_version>)
