// plucker.PluckerLine, triangulate_line (one track) and triangulate_lines (a batch, GIL released,
// threads).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <tuple>

#include "arrays.h"
#include "bindings.h"
#include "parallel.h"
#include "plucker/ceres/line_ml.h"
#include "plucker/geometry/plucker_line.h"
#include "plucker/sim/line_scene.h"

namespace plucker::python {

namespace {

using namespace nb::literals;

PluckerLine CheckedLine(const Vector6d& coords, const char* what) {
  if (!coords.allFinite()) throw nb::value_error((std::string(what) + ": coordinates are not finite").c_str());
  if (coords.squaredNorm() == 0.0)
    throw nb::value_error((std::string(what) + ": all six coordinates are zero (no line)").c_str());
  return PluckerLine(coords);
}

std::string LineRepr(const PluckerLine& line) {
  std::ostringstream out;
  out.precision(17);
  out << "PluckerLine(moment=[" << line.moment()(0) << ", " << line.moment()(1) << ", " << line.moment()(2)
      << "], direction=[" << line.direction()(0) << ", " << line.direction()(1) << ", " << line.direction()(2) << "])";
  return out.str();
}

void BindPluckerLine(nb::module_& m) {
  nb::class_<PluckerLine>(m, "PluckerLine", R"doc(
A 3D line in Plücker coordinates L = (m; d): moment first, then direction (Wu et al. 2015, Eq. 1).

For two points x, y on the line: d = y − x and m = x × y (the moment about the world origin). The
Klein constraint is m·d = 0. L and −L (any nonzero multiple) are the same line; plucker's results are at
unit norm |L| = 1 with the sign as it comes, and every comparison (d_qr, d_orth, d_euclid) is sign
invariant. Lines at infinity have d = 0, lines through the origin m = 0. Coordinates are in the units
of the world frame they are given in.)doc")
      .def(
          "__init__",
          [](PluckerLine* self, const ArrayLike& moment, const ArrayLike& direction) {
            Vector6d coords;
            coords << FixedVector<3>(moment, "moment"), FixedVector<3>(direction, "direction");
            new (self) PluckerLine(CheckedLine(coords, "PluckerLine"));
          },
          "moment"_a, "direction"_a, "The line (m; d) from its moment and direction, taken as given (not normalised).")
      .def_static(
          "from_coords",
          [](const ArrayLike& coords) { return CheckedLine(FixedVector<6>(coords, "coords"), "from_coords"); },
          "coords"_a, "The line from its six coordinates (m; d), taken as given (not normalised).")
      .def_static(
          "from_points",
          [](const ArrayLike& x, const ArrayLike& y) {
            const PluckerLine line = PluckerLine::FromPoints(FixedVector<3>(x, "x"), FixedVector<3>(y, "y"));
            return CheckedLine(line.coords(), "from_points (x and y coincide?)");
          },
          "x"_a, "y"_a, "The line through two distinct 3D points: (x × y ; y − x), not normalised.")
      .def_static(
          "from_point_direction",
          [](const ArrayLike& point, const ArrayLike& direction) {
            const PluckerLine line =
                PluckerLine::FromPointDirection(FixedVector<3>(point, "point"), FixedVector<3>(direction, "direction"));
            return CheckedLine(line.coords(), "from_point_direction (zero direction?)");
          },
          "point"_a, "direction"_a, "The line through `point` along `direction` (nonzero).")
      .def_static(
          "from_planes",
          [](const ArrayLike& a, const ArrayLike& b) {
            const PluckerLine line =
                PluckerLine::FromPlanes(FixedVector<4>(a, "plane_a"), FixedVector<4>(b, "plane_b"));
            return CheckedLine(line.coords(), "from_planes (parallel or equal planes?)");
          },
          "plane_a"_a, "plane_b"_a,
          "The line where two planes meet; a plane (a, b, c, e) is the set of points X with a·x + b·y + c·z + e = 0.")
      .def_prop_ro("moment", &PluckerLine::moment, "m, the first three coordinates (3,).")
      .def_prop_ro("direction", &PluckerLine::direction, "d, the last three coordinates (3,).")
      .def_prop_ro(
          "coords", [](const PluckerLine& line) -> Vector6d { return line.coords(); }, "(m; d) as an array (6,).")
      .def_prop_ro(
          "closest_point",
          [](const PluckerLine& line) {
            if (line.direction().squaredNorm() == 0.0) {
              throw nb::value_error("closest_point: the line is at infinity (direction is zero)");
            }
            return line.PointClosestToOrigin();
          },
          "The point of the line closest to the world origin, d × m / |d|² (3,). ValueError at infinity.")
      .def_prop_ro(
          "unit_direction",
          [](const PluckerLine& line) {
            if (line.direction().squaredNorm() == 0.0) {
              throw nb::value_error("unit_direction: the line is at infinity (direction is zero)");
            }
            return line.UnitDirection();
          },
          "d / |d| (3,).")
      .def_prop_ro("klein_residual", &PluckerLine::KleinResidual, "m·d / |L|²: zero for a line (scale free).")
      .def("normalized", &PluckerLine::Normalized, "The same line at unit norm |L| = 1 (sign kept).")
      .def("sign_aligned_to", &PluckerLine::SignAlignedTo, "reference"_a,
           "This line with its sign flipped if needed so that L·reference ≥ 0.")
      .def(
          "transform",
          [](const PluckerLine& line, std::optional<ArrayLike> rotation, double scale,
             std::optional<ArrayLike> translation) {
            const Eigen::Matrix3d R = rotation ? Matrix3Argument(*rotation, "rotation") : Eigen::Matrix3d::Identity();
            const Eigen::Vector3d t =
                translation ? FixedVector<3>(*translation, "translation") : Eigen::Vector3d::Zero();
            if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0) {
              throw nb::value_error("transform: rotation must be a rotation matrix (RᵀR = I, det R = +1)");
            }
            if (!(scale > 0.0) || !std::isfinite(scale)) throw nb::value_error("transform: scale must be positive");
            return TransformLine(line, R, scale, t);
          },
          "rotation"_a = nb::none(), "scale"_a = 1.0, "translation"_a = nb::none(),
          R"doc(The line after the points move by X' = scale·R·X + t (R a 3×3 rotation, default identity;
e.g. a pose cam_from_world maps world lines into the camera frame). Returned at unit norm:
L' = (scale·R·m + t × R·d ; R·d) / |·|.)doc")
      .def("__repr__", &LineRepr)
      .def(
          "__eq__", [](const PluckerLine& a, const PluckerLine& b) { return a.coords() == b.coords(); },
          "Exact equality of the coordinates (not of the lines: use d_qr for that).")
      .def("__getstate__", [](const PluckerLine& line) -> Vector6d { return line.coords(); })
      .def("__setstate__", [](PluckerLine* self, const Vector6d& coords) { new (self) PluckerLine(coords); });
}

// ---------------------------------------------------------------------------------------------------
// Triangulation.

LineTriangulator FindMethod(const std::string& method) {
  const LineTriangulator triangulate = FindLineTriangulatorWithCeres(method);
  if (!triangulate) {
    RegisterCeresLineTriangulators();
    LineMethod unused;
    throw nb::value_error(("method: " + LineTriangulators().Get(method, &unused).message()).c_str());
  }
  return triangulate;
}

// One view from rows of checked arrays: camera (3, 4), size (2,), points (K, 2), row-major. Reuses
// the storage of `view`.
void FillView(const double* camera, const double* size, const double* points, long num_points, LineObservation* view) {
  view->P = Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(camera);
  view->width = size[0];
  view->height = size[1];
  view->points.resize(static_cast<size_t>(num_points));
  for (long k = 0; k < num_points; ++k) view->points[k] = Eigen::Vector2d(points[2 * k], points[2 * k + 1]);
}

// One track's views: cameras (V, 3, 4), sizes (V, 2), points (V, K, 2).
void FillViews(const double* cameras, const double* sizes, const double* points, long num_views, long points_per_view,
               std::vector<LineObservation>* views) {
  views->resize(static_cast<size_t>(num_views));
  for (long v = 0; v < num_views; ++v) {
    FillView(cameras + 12 * v, sizes + 2 * v, points + 2 * points_per_view * v, points_per_view, &(*views)[v]);
  }
}

LineTriangulation TriangulateLine(const ArrayLike& cameras_in, const ArrayLike& sizes_in, nb::handle observations,
                                  const std::string& method) {
  const LineTriangulator triangulate = FindMethod(method);
  const ArrayIn& cameras = cameras_in.array;
  const ArrayIn& sizes = sizes_in.array;
  CheckShape(cameras, "cameras", {-1, 3, 4}, "(N, 3, 4)");
  const size_t n = cameras.shape(0);
  CheckShape(sizes, "image_sizes", {static_cast<int64_t>(n), 2}, "(N, 2) with N the number of cameras");
  std::vector<LineObservation> views(n);
  if (nb::isinstance<nb::list>(observations) || nb::isinstance<nb::tuple>(observations)) {
    // One (K_i, 2) array per view.
    const size_t count = nb::len(observations);
    if (count != n) {
      throw nb::value_error(("observations: expected one (K, 2) array per camera (" + std::to_string(n) + "), got " +
                             std::to_string(count))
                                .c_str());
    }
    for (size_t i = 0; i < n; ++i) {
      const std::string name = "observations[" + std::to_string(i) + "]";
      const ArrayIn points = AsArray(observations[i], name.c_str());
      CheckShape(points, name.c_str(), {-1, 2}, "(K, 2)");
      FillView(cameras.data() + 12 * i, sizes.data() + 2 * i, points.data(), static_cast<long>(points.shape(0)),
               &views[i]);
    }
  } else {
    const ArrayIn points = AsArray(observations, "observations");
    CheckShape(points, "observations", {static_cast<int64_t>(n), -1, 2},
               "(N, K, 2) or a list of N arrays (K_i, 2), with N the number of cameras");
    FillViews(cameras.data(), sizes.data(), points.data(), static_cast<long>(n), static_cast<long>(points.shape(1)),
              &views);
  }
  nb::gil_scoped_release release;
  return triangulate(views);
}

// The batch result: arrays of T rows, one per track.
struct LineBatch {
  ArrayOut<double> lines;
  ArrayOut<double> algebraic_cost;
  ArrayOut<double> klein_residual;
  ArrayOut<double> duality_gap;
  ArrayOut<int32_t> iterations;
  ArrayOut<int8_t> status;
  ArrayOut<bool> ok;
  std::vector<std::string> messages;
};

LineBatch TriangulateLines(const ArrayLike& cameras_in, const ArrayLike& sizes_in, const ArrayLike& observations_in,
                           const std::string& method, int num_threads) {
  const LineTriangulator triangulate = FindMethod(method);
  const ArrayIn& cameras = cameras_in.array;
  const ArrayIn& sizes = sizes_in.array;
  const ArrayIn& observations = observations_in.array;
  CheckShape(observations, "observations", {-1, -1, -1, 2}, "(T, V, K, 2): T tracks, V views, K points per view");
  const long tracks = static_cast<long>(observations.shape(0));
  const long num_views = static_cast<long>(observations.shape(1));
  const long points_per_view = static_cast<long>(observations.shape(2));
  // Cameras and sizes either shared by every track (V, ...) or per track (T, V, ...).
  const bool shared_cameras = cameras.ndim() == 3;
  if (shared_cameras) {
    CheckShape(cameras, "cameras", {num_views, 3, 4}, "(V, 3, 4) or (T, V, 3, 4), with V the views of observations");
  } else {
    CheckShape(cameras, "cameras", {tracks, num_views, 3, 4},
               "(V, 3, 4) or (T, V, 3, 4), with (T, V) those of observations");
  }
  const bool shared_sizes = sizes.ndim() == 2;
  if (shared_sizes) {
    CheckShape(sizes, "image_sizes", {num_views, 2}, "(V, 2) or (T, V, 2), with V the views of observations");
  } else {
    CheckShape(sizes, "image_sizes", {tracks, num_views, 2}, "(V, 2) or (T, V, 2), with (T, V) those of observations");
  }

  LineBatch batch;
  double *lines, *cost, *klein, *gap;
  int32_t* iterations;
  int8_t* status;
  bool* ok;
  const size_t t = static_cast<size_t>(tracks);
  batch.lines = NewArray<double>({t, 6}, &lines);
  batch.algebraic_cost = NewArray<double>({t}, &cost);
  batch.klein_residual = NewArray<double>({t}, &klein);
  batch.duality_gap = NewArray<double>({t}, &gap);
  batch.iterations = NewArray<int32_t>({t}, &iterations);
  batch.status = NewArray<int8_t>({t}, &status);
  batch.ok = NewArray<bool>({t}, &ok);
  batch.messages.resize(t);
  {
    nb::gil_scoped_release release;
    const int threads = ResolveThreads(num_threads, tracks);
    std::vector<std::vector<LineObservation>> buffers(static_cast<size_t>(threads));
    ParallelFor(tracks, threads, [&](long begin, long end, int thread) {
      std::vector<LineObservation>& views = buffers[static_cast<size_t>(thread)];
      for (long i = begin; i < end; ++i) {
        FillViews(cameras.data() + (shared_cameras ? 0 : 12 * num_views * i),
                  sizes.data() + (shared_sizes ? 0 : 2 * num_views * i),
                  observations.data() + 2 * points_per_view * num_views * i, num_views, points_per_view, &views);
        const LineTriangulation result = triangulate(views);
        ok[i] = result.ok();
        status[i] = static_cast<int8_t>(result.status);
        const Vector6d coords = result.ok() ? result.line.coords() : Vector6d::Constant(std::nan(""));
        for (int k = 0; k < 6; ++k) lines[6 * i + k] = coords(k);
        cost[i] = result.algebraic_cost;
        klein[i] = result.klein_residual;
        gap[i] = result.duality_gap;
        iterations[i] = result.iterations;
        if (!result.ok()) batch.messages[i] = result.message;
      }
    });
  }
  return batch;
}

const char kTriangulateLineDoc[] = R"doc(
Triangulates one line track: the 3D line seen by N ≥ 2 cameras.

cameras:      (N, 3, 4) projection matrices P (world → pixels, x ∝ P·X; any scale and sign, skew allowed).
image_sizes:  (N, 2) width and height in pixels (they set the normalisation of the algebraic cost).
observations: per camera, the measured points on the image line, in P's pixels: a list of N arrays
              (K_i, 2), or one (N, K, 2) array. A segment gives its two endpoints (K = 2).
method:       "opta" (default: the optimal algebraic line, certified by duality), "lina", "lin",
              "opta-enum" (slow cross-check) or "ml" (maximum likelihood: reprojection error from OPTa).

Returns a LineTriangulation: .status "ok" | "degenerate" | "failed" with .message naming the view at
fault (by index), .line (unit norm; None unless ok), .algebraic_cost LᵀAL and .klein_residual in the
track's normalised frame, .duality_gap (OPTa's certificate). Never a NaN: a track that does not
determine a line has a status, not an exception. Two views: every method returns the intersection of
the two back-projected planes. ValueError for malformed arguments (shapes, unknown method).
)doc" PLUCKER_ARRAYS_DOC;

const char kTriangulateLinesDoc[] = R"doc(
Triangulates T line tracks of V views with K measured points each, on `num_threads` threads (0: one per
hardware thread) with the GIL released. Every track is solved exactly as triangulate_line solves it, so
the results are bit for bit the same whatever the thread count.

cameras:      (V, 3, 4) shared by every track, or (T, V, 3, 4).
image_sizes:  (V, 2) or (T, V, 2), pixels.
observations: (T, V, K, 2) pixels (K = 2 for segments).
method:       as for triangulate_line.

Returns a LineBatch of arrays with T rows: .lines (T, 6) unit (m; d), NaN where not ok; .ok (bool);
.status (int8: 0 ok, 1 degenerate, 2 failed); .messages (list of T strings, "" where ok);
.algebraic_cost, .klein_residual, .duality_gap, .iterations. For tracks of different lengths, call
triangulate_line per track or triangulate(model).
)doc" PLUCKER_ARRAYS_DOC;

const char* StatusName(TriangulationStatus status) { return ToString(status); }

// The tracks of plucker_bench's line benchmarks (tools/bench/bench_lines.cc): track i observes segment
// i mod 8 of the paper's scene, drawn in order from one generator, so that the first 64 tracks with
// seed 7, 20 points and σ = 1 are the benchmark's.
std::tuple<ArrayOut<double>, ArrayOut<double>, ArrayOut<double>, ArrayOut<double>> PaperLineTracks(
    int views, long tracks, int points_per_view, double sigma, uint64_t seed) {
  if (views < 2) throw nb::value_error("views: at least 2");
  if (tracks < 0 || points_per_view < 2) throw nb::value_error("tracks must be ≥ 0 and points_per_view ≥ 2");
  const LineScene scene = MakeTwoPlaneScene(views);
  std::mt19937_64 rng(seed);
  double *cameras, *sizes, *observations, *truth;
  const size_t v = static_cast<size_t>(views), k = static_cast<size_t>(points_per_view),
               t = static_cast<size_t>(tracks);
  ArrayOut<double> cameras_out = NewArray<double>({v, 3, 4}, &cameras);
  ArrayOut<double> sizes_out = NewArray<double>({v, 2}, &sizes);
  ArrayOut<double> observations_out = NewArray<double>({t, v, k, 2}, &observations);
  ArrayOut<double> truth_out = NewArray<double>({t, 6}, &truth);
  for (size_t i = 0; i < v; ++i) {
    Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>{cameras + 12 * i} = scene.cameras[i].P;
    sizes[2 * i] = scene.cameras[i].width;
    sizes[2 * i + 1] = scene.cameras[i].height;
  }
  for (size_t i = 0; i < t; ++i) {
    const Segment3D& segment = scene.segments[i % scene.segments.size()];
    const std::vector<LineObservation> track = ObserveSegment(scene, segment, points_per_view, sigma, &rng);
    for (size_t j = 0; j < v; ++j) {
      for (size_t p = 0; p < k; ++p)
        Eigen::Map<Eigen::Vector2d>{observations + 2 * (k * (v * i + j) + p)} = track[j].points[p];
    }
    Eigen::Map<Vector6d>{truth + 6 * i} = segment.Line().coords();
  }
  return {cameras_out, sizes_out, observations_out, truth_out};
}

}  // namespace

void BindLines(nb::module_& m) {
  BindPluckerLine(m);

  nb::class_<LineTriangulation>(m, "LineTriangulation", "The outcome of triangulate_line (see there).")
      .def_prop_ro(
          "status", [](const LineTriangulation& r) { return std::string(StatusName(r.status)); },
          "\"ok\", \"degenerate\" or \"failed\".")
      .def_ro("message", &LineTriangulation::message, "Why not ok (names the view at fault); empty when ok.")
      .def_prop_ro("ok", &LineTriangulation::ok)
      .def_prop_ro(
          "line",
          [](const LineTriangulation& r) -> std::optional<PluckerLine> {
            if (!r.ok()) return std::nullopt;
            return r.line;
          },
          "The world-frame line at unit norm, or None unless ok.")
      .def_ro("algebraic_cost", &LineTriangulation::algebraic_cost,
              "LᵀAL in the track's normalised frame (comparable between methods on one track).")
      .def_ro("klein_residual", &LineTriangulation::klein_residual, "m·d/|L|² of the normalised-frame solution.")
      .def_ro("duality_gap", &LineTriangulation::duality_gap,
              "OPTa: cost minus the dual lower bound, relative to trace(A) (≥ 0; a certificate). 0 for others.")
      .def_ro("iterations", &LineTriangulation::iterations)
      .def("__repr__", [](const LineTriangulation& r) {
        return "LineTriangulation(status='" + std::string(StatusName(r.status)) + "'" +
               (r.ok() ? ", line=" + LineRepr(r.line) : ", message='" + r.message + "'") + ")";
      });

  nb::class_<LineBatch>(m, "LineBatch", "The outcome of triangulate_lines: arrays with one row per track.")
      .def_prop_ro(
          "lines", [](const LineBatch& b) { return b.lines; }, nb::rv_policy::move,
          "(T, 6) unit (m; d) per track; NaN rows where not ok.")
      .def_prop_ro(
          "algebraic_cost", [](const LineBatch& b) { return b.algebraic_cost; }, nb::rv_policy::move,
          "(T,) LᵀAL in each track's normalised frame.")
      .def_prop_ro(
          "klein_residual", [](const LineBatch& b) { return b.klein_residual; }, nb::rv_policy::move, "(T,)")
      .def_prop_ro(
          "duality_gap", [](const LineBatch& b) { return b.duality_gap; }, nb::rv_policy::move,
          "(T,) OPTa's certified gap (0 for other methods).")
      .def_prop_ro(
          "iterations", [](const LineBatch& b) { return b.iterations; }, nb::rv_policy::move, "(T,) int32")
      .def_prop_ro(
          "status", [](const LineBatch& b) { return b.status; }, nb::rv_policy::move,
          "(T,) int8: 0 ok, 1 degenerate, 2 failed.")
      .def_prop_ro(
          "ok", [](const LineBatch& b) { return b.ok; }, nb::rv_policy::move, "(T,) bool")
      .def_ro("messages", &LineBatch::messages, "T strings: why a track is not ok (names the view); \"\" where ok.")
      .def("__len__", [](const LineBatch& b) { return b.messages.size(); });

  m.def("triangulate_line", &TriangulateLine, "cameras"_a, "image_sizes"_a, "observations"_a, "method"_a = "opta",
        nb::sig("def triangulate_line(cameras: numpy.typing.ArrayLike, image_sizes: numpy.typing.ArrayLike, "
                "observations: numpy.typing.ArrayLike | collections.abc.Sequence[numpy.typing.ArrayLike], method: str "
                "= 'opta') "
                "-> LineTriangulation"),
        kTriangulateLineDoc);
  m.def("triangulate_lines", &TriangulateLines, "cameras"_a, "image_sizes"_a, "observations"_a, "method"_a = "opta",
        "num_threads"_a = 0, kTriangulateLinesDoc);
  m.def("line_methods", &LineTriangulatorNamesWithCeres, "The names triangulate_line's `method` accepts.");
  m.def("paper_line_tracks", &PaperLineTracks, nb::kw_only(), "views"_a = 6, "tracks"_a = 64, "points_per_view"_a = 20,
        "sigma"_a = 1.0, "seed"_a = 7, R"doc(
Line tracks of the simulated setup of Wu et al. (2015), Section 6: eight segments on two orthogonal
walls seen by `views` 1024×1024 cameras (focal 1000 px) on an arc 6 units away; track i observes
segment i mod 8 with `points_per_view` evenly spaced points per view plus Gaussian noise of `sigma`
pixels. The defaults give exactly the 64 tracks of plucker_bench's line benchmarks.

Returns (cameras (V, 3, 4), image_sizes (V, 2), observations (T, V, K, 2), true_lines (T, 6)), ready for
triangulate_lines(cameras, image_sizes, observations).)doc");
}  // namespace

}  // namespace plucker::python
