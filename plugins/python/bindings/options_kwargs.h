#pragma once

// Options classes built from keywords: plucker.BundleAdjustmentOptions(constant_poses=True),
// plucker.LineMatchingOptions(min_overlap=0.3). An unknown keyword is a TypeError naming it, so a typo
// is not silently ignored.
#include <nanobind/nanobind.h>

#include <new>
#include <string>
#include <utility>

namespace plucker::python {

// For nb::class_<Options>(...).def("__init__", &InitFromKwargs<Options>, "kwargs"_a, ...): the
// attributes are set on a separate default instance (self is not constructed yet), then copied.
template <typename Options>
void InitFromKwargsOver(Options* self, const Options& defaults, nanobind::kwargs kwargs) {
  nanobind::object options = nanobind::cast(defaults);
  for (auto [key, value] : kwargs) {
    if (!nanobind::hasattr(options, key)) {
      std::string type = nanobind::cast<std::string>(nanobind::type_name(options.type()));
      type = type.substr(type.rfind('.') + 1);  // "plucker._ext.LineMatchingOptions" -> "LineMatchingOptions"
      throw nanobind::type_error((type + ": no option '" + nanobind::cast<std::string>(key) + "'").c_str());
    }
    nanobind::setattr(options, key, value);
  }
  new (self) Options(nanobind::cast<const Options&>(options));
}

// The same over Options' own defaults.
template <typename Options>
void InitFromKwargs(Options* self, nanobind::kwargs kwargs) {
  InitFromKwargsOver(self, Options(), std::move(kwargs));
}

}  // namespace plucker::python
