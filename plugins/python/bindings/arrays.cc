#include "arrays.h"

#include <cmath>

namespace plucker::python {

namespace {

// A numpy array (or scalar) of complex numbers: converting it to float64 would drop the imaginary part.
bool IsComplex(nb::handle object) noexcept {
  PyObject* dtype = PyObject_GetAttrString(object.ptr(), "dtype");
  if (!dtype) {
    PyErr_Clear();
    return false;
  }
  PyObject* kind = PyObject_GetAttrString(dtype, "kind");
  Py_DECREF(dtype);
  if (!kind) {
    PyErr_Clear();
    return false;
  }
  const char* text = PyUnicode_Check(kind) ? PyUnicode_AsUTF8(kind) : nullptr;
  const bool complex = text != nullptr && text[0] == 'c';
  if (!text) PyErr_Clear();
  Py_DECREF(kind);
  return complex;
}

}  // namespace

bool TryAsArray(nb::handle object, ArrayIn* array) noexcept {
  if (IsComplex(object)) return false;
  if (nb::try_cast(object, *array, /*convert=*/true)) return true;
  if (object.is_none() || nb::isinstance<nb::str>(object)) return false;
  // Lists, tuples, scalars: numpy makes the array, nanobind then takes it without a copy.
  PyObject* numpy = PyImport_ImportModule("numpy");
  if (!numpy) {
    PyErr_Clear();
    return false;
  }
  PyObject* converted = PyObject_CallMethod(numpy, "ascontiguousarray", "Os", object.ptr(), "float64");
  Py_DECREF(numpy);
  if (!converted) {
    PyErr_Clear();
    return false;
  }
  const bool ok = nb::try_cast(nb::handle(converted), *array, /*convert=*/true);
  Py_DECREF(converted);  // the ndarray keeps its own reference
  return ok;
}

ArrayIn AsArray(nb::handle object, const char* name) {
  if (IsComplex(object)) {
    throw nb::type_error(
        (std::string(name) + ": complex numbers have no float64 value (pass .real if that is meant)").c_str());
  }
  ArrayIn array;
  if (nb::try_cast(object, array, /*convert=*/true)) return array;
  // Lists, tuples, scalars: numpy makes the array, nanobind then takes it without a copy.
  nb::object converted;
  try {
    converted = nb::module_::import_("numpy").attr("ascontiguousarray")(object, "float64");
  } catch (const nb::python_error& e) {
    throw nb::value_error((std::string(name) + ": expected an array of numbers (float64), got " +
                           nb::type_name(object.type()).c_str() + " (" + e.what() + ")")
                              .c_str());
  }
  if (!nb::try_cast(converted, array, /*convert=*/true)) {
    throw nb::value_error((std::string(name) + ": expected an array of numbers (float64)").c_str());
  }
  return array;
}

std::string ShapeString(const ArrayIn& array) {
  std::string text = "(";
  for (size_t i = 0; i < array.ndim(); ++i) {
    text += (i ? ", " : "") + std::to_string(array.shape(i));
  }
  return text + (array.ndim() == 1 ? ",)" : ")");
}

void CheckShape(const ArrayIn& array, const char* name, std::initializer_list<int64_t> shape, const char* expected) {
  bool ok = array.ndim() == shape.size();
  size_t i = 0;
  for (int64_t extent : shape) {
    if (!ok) break;
    ok = extent < 0 || static_cast<int64_t>(array.shape(i)) == extent;
    ++i;
  }
  if (!ok) {
    throw nb::value_error((std::string(name) + ": expected shape " + expected + ", got " + ShapeString(array)).c_str());
  }
}

void CheckFinite(const ArrayIn& array, const char* name) {
  const double* data = array.data();
  for (size_t i = 0; i < array.size(); ++i) {
    if (!std::isfinite(data[i])) {
      throw nb::value_error((std::string(name) + ": element " + std::to_string(i) + " (flat index) is " +
                             (std::isnan(data[i]) ? "NaN" : "infinite"))
                                .c_str());
    }
  }
}

Eigen::Matrix3d Matrix3Argument(const ArrayLike& argument, const char* name) {
  const ArrayIn& array = argument.array;
  CheckShape(array, name, {3, 3}, "(3, 3)");
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(array.data());
}

}  // namespace plucker::python
