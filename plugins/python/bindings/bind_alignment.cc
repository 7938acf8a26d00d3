// align_models(reference, estimate, method): the similarity `plucker evaluate` applies to an estimate
// before comparing it with its reference (plucker/evaluation/model_alignment.h), for callers that need it
// on its own — the viewer's --compare (plucker.view) draws two models in one frame with exactly that
// transform, so what it shows is what evaluate measured.
#include "opaque_types.h"  // first: see there

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>

#include <string>

#include "arrays.h"  // nb
#include "bindings.h"
#include "errors.h"
#include "plucker/evaluation/model_alignment.h"

namespace plucker::python {

namespace {

using namespace nb::literals;
using evaluation::Alignment;

Alignment AlignModels(const colmap::Reconstruction& reference, const colmap::Reconstruction& estimate,
                      const std::string& method) {
  evaluation::AlignmentMethod parsed;
  if (!evaluation::ParseAlignmentMethod(method, &parsed)) {
    throw nb::value_error(("method: expected \"cameras\", \"points\" or \"none\", got '" + method + "'").c_str());
  }
  // evaluate() validates both models first; so does this, so that a bad model fails the same way.
  ThrowIfError(colmap::ValidateReconstruction(reference));
  ThrowIfError(colmap::ValidateReconstruction(estimate));
  nb::gil_scoped_release release;
  return evaluation::AlignEstimate(reference, estimate, parsed);
}

}  // namespace

void BindAlignment(nb::module_& m) {
  nb::class_<Alignment>(m, "ModelAlignment", R"doc(
The similarity that maps an estimate's coordinates to its reference's, X_ref = s·R·X_est + t, as
`plucker evaluate --align` computes it (least squares, Umeyama 1991).)doc")
      .def_prop_ro(
          "method", [](const Alignment& a) { return std::string(evaluation::AlignmentMethodName(a.method)); },
          "\"cameras\", \"points\" or \"none\".")
      .def_ro("applied", &Alignment::applied,
              "False for \"none\" or when there were too few usable correspondences (< 3, or all at one point): "
              "then reference_from_estimate is the identity and not_applied says why.")
      .def_ro("correspondences", &Alignment::correspondences)
      .def_ro("rms", &Alignment::rms, "RMS distance of the correspondences after alignment, reference units.")
      // By value: a copy the caller owns, not a view into this object.
      .def_prop_ro(
          "reference_from_estimate", [](const Alignment& a) -> Eigen::Matrix4d { return a.reference_from_estimate; },
          "(4, 4) [s·R t; 0 1] (a copy).")
      .def_ro("not_applied", &Alignment::not_applied,
              "Why a similarity was asked for and not applied, e.g. \"only 2 images are in both models (by "
              "NAME); 3 are needed\"; \"\" otherwise.")
      .def("__repr__", [](const Alignment& a) {
        std::string text = std::string("ModelAlignment(method='") + evaluation::AlignmentMethodName(a.method) +
                           "', applied=" + (a.applied ? "True" : "False") +
                           ", correspondences=" + std::to_string(a.correspondences) + ", rms=" + std::to_string(a.rms);
        if (!a.not_applied.empty()) text += ", not_applied='" + a.not_applied + "'";
        return text + ")";
      });

  m.def("align_models", &AlignModels, "reference"_a, "estimate"_a, "method"_a = "cameras", R"doc(
The similarity that brings `estimate` into `reference`'s frame, exactly as evaluate(reference, estimate,
align=method) applies it: "cameras" (default; the camera centres of the images both have, matched by
image name), "points" (the 3D points both have, by POINT3D_ID when the ids name the same observations)
or "none" (the identity). Returns a ModelAlignment; with too few correspondences it is not applied (the
identity, and not_applied says why), as in evaluate. ModelError if either model is invalid, ValueError
for an unknown method.)doc");
}

}  // namespace plucker::python
