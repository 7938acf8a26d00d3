#pragma once

// One function per part of the module, each in its own bind_*.cc; module.cc calls them in order.
#include <nanobind/nanobind.h>

namespace plucker::python {

void BindLines(nanobind::module_& m);        // PluckerLine, triangulate_line, triangulate_lines
void BindPoints(nanobind::module_& m);       // triangulate_point, triangulate_points
void BindMetrics(nanobind::module_& m);      // d_qr, d_orth, d_euclid, line_angle, line_distance
void BindModel(nanobind::module_& m);        // Reconstruction and its elements, model files
void BindPipeline(nanobind::module_& m);     // triangulate, refine, evaluate, simulate, track views
void BindDetection(nanobind::module_& m);    // detect_lines (only with plugins/opencv)
void BindMatching(nanobind::module_& m);     // LineMatchingOptions, match_lines
void BindMapping(nanobind::module_& m);      // map_lines (only with OpenCV)
void BindDistributed(nanobind::module_& m);  // MapLinesJob, run_*_task, MapLinesOutput (after BindMapping)
void BindLineMaps(nanobind::module_& m);     // export_line_map, import_line_map (OBJ, PLY, LIMAP, Line3D++, VGG)
void BindAlignment(nanobind::module_& m);    // ModelAlignment, align_models (evaluate's similarity)
void BindImageMaps(nanobind::module_& m);    // read_image_maps (image_maps.txt)

}  // namespace plucker::python
