#pragma once

// numpy arrays in and out of the bindings.
//
// In: every array argument is an ArrayLike (typed numpy.typing.ArrayLike in the stubs) holding an
// ArrayIn — float64, C-contiguous, on the CPU. nanobind converts other arrays (float32, int, Fortran
// order, anything with the buffer protocol) to that on the way in; lists and tuples go through
// numpy.ascontiguousarray first. Shapes are then checked by the functions, so that a wrong shape is a
// ValueError that names the argument and both shapes ("cameras: expected shape (N, 3, 4), got (5, 3)")
// instead of nanobind's generic "incompatible function arguments".
// Complex arrays are refused (their imaginary part would be dropped silently): the caster fails, so
// nanobind raises its TypeError, and AsArray raises one naming the argument.
// Out: NewArray allocates an array that numpy owns (freed with it); the bindings fill it.

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "plucker/types.h"

// The conversion as the docstrings of functions that take arrays state it (appended to them).
#define PLUCKER_ARRAYS_DOC                                                                                     \
  "\nArrays: anything numpy turns into real numbers. float64 is used as it is; float32, integers, booleans,\n" \
  "lists and other memory orders are converted to a C-contiguous float64 copy (exactly: float32 and\n"         \
  "integers up to 2^53 have float64 values); complex arrays are refused (TypeError), not truncated.\n"

namespace plucker::python {

namespace nb = nanobind;

using ArrayIn = nb::ndarray<const double, nb::c_contig, nb::device::cpu>;
template <typename T>
using ArrayOut = nb::ndarray<nb::numpy, T>;

// An argument that was converted to ArrayIn (see the type caster below).
struct ArrayLike {
  ArrayIn array;
};

// Any array-like (ndarray, list, tuple, scalar) as a float64 C-contiguous array; ValueError naming
// `name` if numpy cannot make one of it.
ArrayIn AsArray(nb::handle object, const char* name);
// The same without raising: false if numpy cannot make an array of it.
bool TryAsArray(nb::handle object, ArrayIn* array) noexcept;

// Checks that `array` has the given shape; -1 matches any extent. `expected` is the shape as the
// message should state it, e.g. "(N, 3, 4)". Throws nb::value_error.
void CheckShape(const ArrayIn& array, const char* name, std::initializer_list<int64_t> shape, const char* expected);
// "(5, 3)"
std::string ShapeString(const ArrayIn& array);

// Throws nb::value_error naming `name` and the flat index of the first NaN/Inf, if any.
void CheckFinite(const ArrayIn& array, const char* name);

// Row-major views of checked arrays.
inline Matrix34d CameraAt(const ArrayIn& cameras, size_t index) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>(cameras.data() + 12 * index);
}
inline Eigen::Vector2d Vector2At(const ArrayIn& array, size_t index) {
  return Eigen::Map<const Eigen::Vector2d>(array.data() + 2 * index);
}
inline Eigen::Vector3d Vector3At(const ArrayIn& array, size_t index) {
  return Eigen::Map<const Eigen::Vector3d>(array.data() + 3 * index);
}
inline Vector6d Vector6At(const ArrayIn& array, size_t index) {
  return Eigen::Map<const Vector6d>(array.data() + 6 * index);
}

// A fixed-size vector argument, e.g. a 3D point: ValueError unless it has exactly N elements.
template <int N>
Eigen::Matrix<double, N, 1> FixedVector(const ArrayLike& argument, const char* name) {
  const ArrayIn& array = argument.array;
  CheckShape(array, name, {N}, N == 3 ? "(3,)" : N == 4 ? "(4,)" : N == 6 ? "(6,)" : "(2,)");
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(array.data());
}
// A 3×3 matrix argument (row-major as numpy gives it).
Eigen::Matrix3d Matrix3Argument(const ArrayLike& argument, const char* name);

// A new C-contiguous array of the given shape, owned by Python.
template <typename T>
ArrayOut<T> NewArray(std::initializer_list<size_t> shape, T** data) {
  size_t size = 1;
  for (size_t extent : shape) size *= extent;
  T* buffer = new T[size > 0 ? size : 1]();
  nb::capsule owner(buffer, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  *data = buffer;
  return ArrayOut<T>(buffer, shape, owner);
}

template <typename T>
ArrayOut<T> VectorToArray(const std::vector<T>& values) {
  T* data = nullptr;
  ArrayOut<T> array = NewArray<T>({values.size()}, &data);
  for (size_t i = 0; i < values.size(); ++i) data[i] = values[i];
  return array;
}

}  // namespace plucker::python

namespace nanobind::detail {

template <>
struct type_caster<plucker::python::ArrayLike> {
  NB_TYPE_CASTER(plucker::python::ArrayLike, const_name("numpy.typing.ArrayLike"))
  bool from_python(handle src, uint32_t, cleanup_list*) noexcept {
    return plucker::python::TryAsArray(src, &value.array);
  }
  static handle from_cpp(const plucker::python::ArrayLike& value, rv_policy policy, cleanup_list* cleanup) noexcept {
    return make_caster<plucker::python::ArrayIn>::from_cpp(value.array, policy, cleanup);
  }
};

}  // namespace nanobind::detail
