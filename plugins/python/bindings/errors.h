#pragma once

// The exceptions the module raises besides ValueError (bad arguments: shapes, names, NaN/Inf):
//   plucker.ModelError — a model that cannot be read, written or used: the C++ message names the file and
//   line (or byte offset) or the element at fault, e.g. "model/cameras.txt:5: unknown camera model 'X'".
// The C++ layers return statuses and never throw for bad input; the bindings turn a failed status into
// one of these.

#include <stdexcept>
#include <string>

#include "plucker/base/status.h"

namespace plucker::python {

struct ModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws ModelError with the status' message unless it is ok.
inline void ThrowIfError(const Status& status) {
  if (!status.ok()) throw ModelError(status.message());
}

}  // namespace plucker::python
