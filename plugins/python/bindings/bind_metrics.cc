// plucker.d_qr, d_orth, d_euclid (Wu et al. 2015, Section 5) and line_angle, line_distance: for two
// PluckerLines, or vectorised over arrays of lines (6,) / (N, 6) with broadcasting of a single line.
#include <nanobind/stl/string.h>

#include <cmath>

#include "arrays.h"
#include "bindings.h"
#include "plucker/geometry/plucker_line.h"
#include "plucker/metrics/line_metrics.h"

namespace plucker::python {

namespace {

using namespace nb::literals;
using Metric = double (*)(const PluckerLine&, const PluckerLine&);

// A line argument's rows: (6,) is one line (broadcast), (N, 6) N lines.
struct LineRows {
  const double* data = nullptr;
  long rows = 1;
  bool single = true;
};

LineRows CheckLines(const ArrayIn& array, const char* name, bool finite_direction) {
  LineRows lines;
  if (array.ndim() == 1) {
    CheckShape(array, name, {6}, "(6,) or (N, 6)");
  } else {
    CheckShape(array, name, {-1, 6}, "(6,) or (N, 6)");
    lines.rows = static_cast<long>(array.shape(0));
    lines.single = false;
  }
  lines.data = array.data();
  for (long i = 0; i < lines.rows; ++i) {
    const Vector6d coords = Eigen::Map<const Vector6d>(lines.data + 6 * i);
    const std::string row = lines.single ? std::string(name) : std::string(name) + "[" + std::to_string(i) + "]";
    if (!coords.allFinite()) throw nb::value_error((row + ": coordinates are not finite").c_str());
    if (coords.squaredNorm() == 0.0) throw nb::value_error((row + ": all six coordinates are zero (no line)").c_str());
    if (finite_direction && coords.tail<3>().squaredNorm() == 0.0) {
      throw nb::value_error((row + ": the line is at infinity (direction is zero)").c_str());
    }
  }
  return lines;
}

void CheckLine(const PluckerLine& line, const char* name, bool finite_direction) {
  const Vector6d& coords = line.coords();
  if (!coords.allFinite()) throw nb::value_error((std::string(name) + ": coordinates are not finite").c_str());
  if (coords.squaredNorm() == 0.0)
    throw nb::value_error((std::string(name) + ": all six coordinates are zero").c_str());
  if (finite_direction && coords.tail<3>().squaredNorm() == 0.0) {
    throw nb::value_error((std::string(name) + ": the line is at infinity (direction is zero)").c_str());
  }
}

template <Metric metric, bool kFiniteDirection>
double OnLines(const PluckerLine& a, const PluckerLine& b) {
  CheckLine(a, "a", kFiniteDirection);
  CheckLine(b, "b", kFiniteDirection);
  return metric(a, b);
}

template <Metric metric, bool kFiniteDirection>
nb::object OnArrays(const ArrayLike& a_in, const ArrayLike& b_in) {
  const LineRows a = CheckLines(a_in.array, "a", kFiniteDirection);
  const LineRows b = CheckLines(b_in.array, "b", kFiniteDirection);
  if (a.single && b.single) {
    return nb::float_(
        metric(PluckerLine(Eigen::Map<const Vector6d>(a.data)), PluckerLine(Eigen::Map<const Vector6d>(b.data))));
  }
  if (!a.single && !b.single && a.rows != b.rows) {
    throw nb::value_error(
        ("a and b: expected the same number of lines, got " + std::to_string(a.rows) + " and " + std::to_string(b.rows))
            .c_str());
  }
  const long n = a.single ? b.rows : a.rows;
  double* out = nullptr;
  ArrayOut<double> result = NewArray<double>({static_cast<size_t>(n)}, &out);
  {
    nb::gil_scoped_release release;
    for (long i = 0; i < n; ++i) {
      const PluckerLine la(Eigen::Map<const Vector6d>(a.data + (a.single ? 0 : 6 * i)));
      const PluckerLine lb(Eigen::Map<const Vector6d>(b.data + (b.single ? 0 : 6 * i)));
      out[i] = metric(la, lb);
    }
  }
  return nb::cast(result);
}

template <Metric metric, bool kFiniteDirection>
void DefineMetric(nb::module_& m, const char* name, const char* doc) {
  m.def(name, &OnLines<metric, kFiniteDirection>, "a"_a, "b"_a, doc);
  m.def(name, &OnArrays<metric, kFiniteDirection>, "a"_a, "b"_a,
        nb::sig((std::string("def ") + name +
                 "(a: numpy.typing.ArrayLike, b: numpy.typing.ArrayLike) -> float | numpy.ndarray")
                    .c_str()),
        doc);
}

}  // namespace

void BindMetrics(nb::module_& m) {
  DefineMetric<&QuasiRiemannianLineDistance, false>(m, "d_qr", R"doc(
The quasi-Riemannian distance d_QR between lines (Wu et al. 2015, Eqs. 79, 97–98), radians: the length
on the unit sphere of R⁶ of the Klein projection of the chord between L and ±L' (adaptive Gauss–Kronrod
to 1e-12; the closed form arccos(L·L') for coplanar lines).

a, b: PluckerLines, or arrays of Plücker coordinates (m; d) of any norm and sign, (6,) or (N, 6) — a
single line is compared with each of the others. Returns a float, or an (N,) array. Sign invariant, not
frame invariant (measured in the frame given). ValueError for a zero or non-finite line.
)doc" PLUCKER_ARRAYS_DOC);
  DefineMetric<&OrthogonalLineDistance, false>(m, "d_orth", R"doc(
The orthogonal distance d_o (Wu et al. 2015, Eqs. 71–77), radians: the angular distance on SO(3) × SO(2)
between the orthonormal representations, with the Eq. 75 cases for lines through the origin and at
infinity. Arguments and broadcasting as for d_qr.)doc");
  DefineMetric<&EuclideanLineDistance, false>(m, "d_euclid", R"doc(
d_E = min(|L − L'|, |L + L'|) between the unit-norm representatives (no unit). Arguments and
broadcasting as for d_qr.)doc");
  DefineMetric<&LineAngle, true>(m, "line_angle", R"doc(
The angle between the directions of two finite lines, radians in [0, π/2]. Arguments as for d_qr.)doc");
  DefineMetric<&LineDistance, true>(m, "line_distance", R"doc(
The Euclidean distance between two finite lines, in world units. Arguments as for d_qr.)doc");
}

}  // namespace plucker::python
