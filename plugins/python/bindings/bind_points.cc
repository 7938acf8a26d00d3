// plucker.triangulate_point (one track) and triangulate_points (a batch, GIL released, threads).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <optional>

#include "arrays.h"
#include "bindings.h"
#include "parallel.h"
#include "plucker/triangulation/point_triangulators.h"

namespace plucker::python {

namespace {

using namespace nb::literals;

PointTriangulator FindMethod(const std::string& method) {
  const PointTriangulator triangulate = FindPointTriangulator(method);
  if (!triangulate) {
    PointTriangulator unused = nullptr;
    throw nb::value_error(("method: " + PointTriangulators().Get(method, &unused).message()).c_str());
  }
  return triangulate;
}

// Optional per-view arrays of a track: either absent, shared (V, ...) or per track (T, V, ...).
struct PerView {
  const double* data = nullptr;
  long track_stride = 0;  // doubles between tracks (0 when shared)
};

PerView CheckPerView(const std::optional<ArrayLike>& argument, const char* name, long tracks, long views, int width,
                     bool batch) {
  PerView per_view;
  if (!argument) return per_view;
  const ArrayIn& array = argument->array;
  const std::string shared = width > 1 ? "(V, " + std::to_string(width) + ")" : "(V,)";
  const std::string per_track = width > 1 ? "(T, V, " + std::to_string(width) + ")" : "(T, V)";
  const std::string expected = batch ? shared + " or " + per_track + ", with (T, V) those of observations"
                                     : (width > 1 ? "(N, " + std::to_string(width) + ")" : "(N,)") +
                                           std::string(" with N the number of cameras");
  const size_t shared_ndim = width > 1 ? 2 : 1;
  if (array.ndim() == shared_ndim) {
    if (width > 1) CheckShape(array, name, {views, width}, expected.c_str());
    else CheckShape(array, name, {views}, expected.c_str());
  } else if (batch) {
    if (width > 1) CheckShape(array, name, {tracks, views, width}, expected.c_str());
    else CheckShape(array, name, {tracks, views}, expected.c_str());
    per_view.track_stride = views * width;
  } else {
    CheckShape(array, name, {views, width}, expected.c_str());  // raises with the expected shape
  }
  per_view.data = array.data();
  return per_view;
}

void FillViews(const double* cameras, const double* points, const PerView& sizes, const PerView& signs, long track,
               long num_views, std::vector<PointObservation>* views) {
  views->resize(static_cast<size_t>(num_views));
  for (long v = 0; v < num_views; ++v) {
    PointObservation& view = (*views)[v];
    view.P = Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(cameras + 12 * v);
    view.point = Eigen::Vector2d(points[2 * v], points[2 * v + 1]);
    if (sizes.data) {
      view.width = sizes.data[sizes.track_stride * track + 2 * v];
      view.height = sizes.data[sizes.track_stride * track + 2 * v + 1];
    }
    if (signs.data) view.depth_sign = signs.data[signs.track_stride * track + v];
  }
}

PointTriangulation TriangulatePoint(const ArrayLike& cameras_in, const ArrayLike& observations_in,
                                    const std::optional<ArrayLike>& sizes_in, const std::string& method,
                                    const std::optional<ArrayLike>& signs_in) {
  const PointTriangulator triangulate = FindMethod(method);
  const ArrayIn& cameras = cameras_in.array;
  const ArrayIn& observations = observations_in.array;
  CheckShape(cameras, "cameras", {-1, 3, 4}, "(N, 3, 4)");
  const long n = static_cast<long>(cameras.shape(0));
  CheckShape(observations, "observations", {n, 2}, "(N, 2) with N the number of cameras");
  const PerView sizes = CheckPerView(sizes_in, "image_sizes", 1, n, 2, false);
  const PerView signs = CheckPerView(signs_in, "depth_signs", 1, n, 1, false);
  std::vector<PointObservation> views;
  FillViews(cameras.data(), observations.data(), sizes, signs, 0, n, &views);
  nb::gil_scoped_release release;
  return triangulate(views);
}

struct PointBatch {
  ArrayOut<double> points;
  ArrayOut<double> points_homogeneous;
  ArrayOut<double> reprojection_errors;
  ArrayOut<double> squared_error;
  ArrayOut<double> triangulation_angle;
  ArrayOut<int32_t> iterations;
  ArrayOut<int8_t> status;
  ArrayOut<bool> ok;
  std::vector<std::string> messages;
};

PointBatch TriangulatePoints(const ArrayLike& cameras_in, const ArrayLike& observations_in,
                             const std::optional<ArrayLike>& sizes_in, const std::string& method,
                             const std::optional<ArrayLike>& signs_in, int num_threads) {
  const PointTriangulator triangulate = FindMethod(method);
  const ArrayIn& cameras = cameras_in.array;
  const ArrayIn& observations = observations_in.array;
  CheckShape(observations, "observations", {-1, -1, 2}, "(T, V, 2): T tracks of V views");
  const long tracks = static_cast<long>(observations.shape(0));
  const long num_views = static_cast<long>(observations.shape(1));
  const bool shared_cameras = cameras.ndim() == 3;
  if (shared_cameras) {
    CheckShape(cameras, "cameras", {num_views, 3, 4}, "(V, 3, 4) or (T, V, 3, 4), with V the views of observations");
  } else {
    CheckShape(cameras, "cameras", {tracks, num_views, 3, 4},
               "(V, 3, 4) or (T, V, 3, 4), with (T, V) those of observations");
  }
  const PerView sizes = CheckPerView(sizes_in, "image_sizes", tracks, num_views, 2, true);
  const PerView signs = CheckPerView(signs_in, "depth_signs", tracks, num_views, 1, true);

  PointBatch batch;
  double *points, *homogeneous, *reprojection, *squared, *angle;
  int32_t* iterations;
  int8_t* status;
  bool* ok;
  const size_t t = static_cast<size_t>(tracks);
  batch.points = NewArray<double>({t, 3}, &points);
  batch.points_homogeneous = NewArray<double>({t, 4}, &homogeneous);
  batch.reprojection_errors = NewArray<double>({t, static_cast<size_t>(num_views)}, &reprojection);
  batch.squared_error = NewArray<double>({t}, &squared);
  batch.triangulation_angle = NewArray<double>({t}, &angle);
  batch.iterations = NewArray<int32_t>({t}, &iterations);
  batch.status = NewArray<int8_t>({t}, &status);
  batch.ok = NewArray<bool>({t}, &ok);
  batch.messages.resize(t);
  {
    nb::gil_scoped_release release;
    const int threads = ResolveThreads(num_threads, tracks);
    std::vector<std::vector<PointObservation>> buffers(static_cast<size_t>(threads));
    ParallelFor(tracks, threads, [&](long begin, long end, int thread) {
      std::vector<PointObservation>& views = buffers[static_cast<size_t>(thread)];
      const double nan = std::nan("");
      for (long i = begin; i < end; ++i) {
        FillViews(cameras.data() + (shared_cameras ? 0 : 12 * num_views * i), observations.data() + 2 * num_views * i,
                  sizes, signs, i, num_views, &views);
        const PointTriangulation r = triangulate(views);
        ok[i] = r.ok();
        status[i] = static_cast<int8_t>(r.status);
        for (int k = 0; k < 3; ++k) points[3 * i + k] = r.has_point() ? r.point(k) : nan;
        for (int k = 0; k < 4; ++k) homogeneous[4 * i + k] = r.point_homogeneous(k);
        for (long v = 0; v < num_views; ++v) {
          reprojection[num_views * i + v] =
              v < static_cast<long>(r.reprojection_errors.size()) ? r.reprojection_errors[v] : nan;
        }
        squared[i] = r.has_point() ? r.squared_error : nan;
        angle[i] = r.triangulation_angle;
        iterations[i] = r.iterations;
        if (!r.ok()) batch.messages[i] = r.message;
      }
    });
  }
  return batch;
}

const char kTriangulatePointDoc[] = R"doc(
Triangulates one point track seen by N ≥ 2 cameras.

cameras:      (N, 3, 4) projection matrices P (x ∝ P·X; any scale and sign, skew allowed).
observations: (N, 2) the measured image points, in P's pixels.
image_sizes:  optional (N, 2) width, height in pixels: the scale f0 of Kanatani's scaled coordinates and
              the normalisation of the linear solve (without it the observations' magnitude is used).
method:       "trifocal" (default: Kanatani et al.'s optimal correction; two-view at N = 2), "dlt",
              "two-view" (N = 2), "ml" (Levenberg–Marquardt from DLT) or "trifocal-dense" (the paper's
              O(N³) version).
depth_signs:  optional (N,) +1 (default) or −1 per camera: −1 for cameras whose image axes are mirrored
              (det K < 0, as in the VGG sets), so that cheirality is judged correctly.

Returns a PointTriangulation: .status "ok" | "behind-camera" | "at-infinity" | "degenerate" | "failed"
with .message naming the view at fault; .point (3,) (None unless a point was computed),
.point_homogeneous (4,) unit norm, .reprojection_errors (N,) pixels, .squared_error (pixels²),
.triangulation_angle (radians). ValueError for malformed arguments.
)doc" PLUCKER_ARRAYS_DOC;

const char kTriangulatePointsDoc[] = R"doc(
Triangulates T point tracks of V views each on `num_threads` threads (0: one per hardware thread), GIL
released; each track exactly as triangulate_point does it (bit for bit, whatever the thread count).

cameras:      (V, 3, 4) shared by every track, or (T, V, 3, 4).
observations: (T, V, 2) pixels.
image_sizes:  optional (V, 2) or (T, V, 2).  depth_signs: optional (V,) or (T, V).

Returns a PointBatch: .points (T, 3) (NaN where no point was computed), .points_homogeneous (T, 4),
.reprojection_errors (T, V) pixels, .squared_error (T,), .triangulation_angle (T,) radians,
.iterations, .ok (bool), .status (int8: 0 ok, 1 behind-camera, 2 at-infinity, 3 degenerate, 4 failed),
.messages (T strings, "" where ok).
)doc" PLUCKER_ARRAYS_DOC;

}  // namespace

void BindPoints(nb::module_& m) {
  nb::class_<PointTriangulation>(m, "PointTriangulation", "The outcome of triangulate_point (see there).")
      .def_prop_ro(
          "status", [](const PointTriangulation& r) { return std::string(ToString(r.status)); },
          "\"ok\", \"behind-camera\", \"at-infinity\", \"degenerate\" or \"failed\".")
      .def_ro("message", &PointTriangulation::message, "Why not ok (names the view at fault); empty when ok.")
      .def_prop_ro("ok", &PointTriangulation::ok)
      .def_prop_ro(
          "point",
          [](const PointTriangulation& r) -> std::optional<Eigen::Vector3d> {
            if (!r.has_point()) return std::nullopt;
            return r.point;
          },
          "The world point (3,), or None unless computed (ok or behind-camera).")
      .def_prop_ro(
          "point_homogeneous", [](const PointTriangulation& r) -> Eigen::Vector4d { return r.point_homogeneous; },
          "Unit-norm homogeneous point (4,), also for at-infinity (the direction).")
      .def_prop_ro(
          "reprojection_errors", [](const PointTriangulation& r) { return VectorToArray(r.reprojection_errors); },
          nb::rv_policy::move, "|P_k·X − x_k| per view, pixels (N,).")
      .def_ro("squared_error", &PointTriangulation::squared_error, "Σ reprojection_errors², pixels².")
      .def_ro("scaled_error", &PointTriangulation::scaled_error, "The method's own objective (Kanatani's E).")
      .def_ro("f0", &PointTriangulation::f0, "The scale of the scaled coordinates, pixels.")
      .def_ro("iterations", &PointTriangulation::iterations)
      .def_ro("triangulation_angle", &PointTriangulation::triangulation_angle,
              "Largest angle between two rays, radians.")
      .def_ro("behind_camera", &PointTriangulation::behind_camera, "Per view: the point has negative depth there.")
      .def("__repr__", [](const PointTriangulation& r) {
        std::string text = "PointTriangulation(status='" + std::string(ToString(r.status)) + "'";
        if (r.has_point()) {
          text += ", point=[" + std::to_string(r.point(0)) + ", " + std::to_string(r.point(1)) + ", " +
                  std::to_string(r.point(2)) + "]";
        }
        if (!r.ok()) text += ", message='" + r.message + "'";
        return text + ")";
      });

  nb::class_<PointBatch>(m, "PointBatch", "The outcome of triangulate_points: arrays with one row per track.")
      .def_prop_ro(
          "points", [](const PointBatch& b) { return b.points; }, nb::rv_policy::move,
          "(T, 3); NaN rows where no point was computed.")
      .def_prop_ro(
          "points_homogeneous", [](const PointBatch& b) { return b.points_homogeneous; }, nb::rv_policy::move,
          "(T, 4) unit norm.")
      .def_prop_ro(
          "reprojection_errors", [](const PointBatch& b) { return b.reprojection_errors; }, nb::rv_policy::move,
          "(T, V) pixels.")
      .def_prop_ro(
          "squared_error", [](const PointBatch& b) { return b.squared_error; }, nb::rv_policy::move, "(T,) pixels².")
      .def_prop_ro(
          "triangulation_angle", [](const PointBatch& b) { return b.triangulation_angle; }, nb::rv_policy::move,
          "(T,) radians.")
      .def_prop_ro(
          "iterations", [](const PointBatch& b) { return b.iterations; }, nb::rv_policy::move, "(T,) int32")
      .def_prop_ro(
          "status", [](const PointBatch& b) { return b.status; }, nb::rv_policy::move,
          "(T,) int8: 0 ok, 1 behind-camera, 2 at-infinity, 3 degenerate, 4 failed.")
      .def_prop_ro(
          "ok", [](const PointBatch& b) { return b.ok; }, nb::rv_policy::move, "(T,) bool")
      .def_ro("messages", &PointBatch::messages, "T strings; \"\" where ok.")
      .def("__len__", [](const PointBatch& b) { return b.messages.size(); });

  m.def("triangulate_point", &TriangulatePoint, "cameras"_a, "observations"_a, "image_sizes"_a = nb::none(),
        "method"_a = kDefaultPointTriangulator, "depth_signs"_a = nb::none(), kTriangulatePointDoc);
  m.def("triangulate_points", &TriangulatePoints, "cameras"_a, "observations"_a, "image_sizes"_a = nb::none(),
        "method"_a = kDefaultPointTriangulator, "depth_signs"_a = nb::none(), "num_threads"_a = 0,
        kTriangulatePointsDoc);
  m.def("point_methods", &PointTriangulatorNames, "The names triangulate_point's `method` accepts.");
}

}  // namespace plucker::python
