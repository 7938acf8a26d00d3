// plucker._ext: the compiled part of the Python package (see plugins/python/README.md).
#include <nanobind/nanobind.h>

#include "bindings.h"
#include "errors.h"
#include "plucker/version.h"

NB_MODULE(_ext, m) {
  m.doc() = "plucker's C++ core, COLMAP model layer, pipeline and Ceres refinement (import plucker instead).";
  m.attr("__version__") = PLUCKER_VERSION_STRING;  // project(plucker VERSION ...), as `plucker --version`
  nanobind::exception<plucker::python::ModelError>(m, "ModelError");
  plucker::python::BindLines(m);
  plucker::python::BindPoints(m);
  plucker::python::BindMetrics(m);
  plucker::python::BindModel(m);
  plucker::python::BindPipeline(m);
  plucker::python::BindMatching(m);
  plucker::python::BindLineMaps(m);
  plucker::python::BindAlignment(m);
  plucker::python::BindImageMaps(m);
#ifdef PLUCKER_PYTHON_WITH_OPENCV
  plucker::python::BindDetection(m);
#endif
#ifdef PLUCKER_PYTHON_WITH_MAPPING
  plucker::python::BindMapping(m);
  plucker::python::BindDistributed(m);
#endif
}
