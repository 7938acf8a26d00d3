#pragma once

#include <string>
#include <vector>

#include "plucker/base/registry.h"
#include "plucker/triangulation/algebraic_line_problem.h"

namespace plucker {

// The line triangulation methods by name, for the command line (`--lines NAME`) and the experiment:
//   lin        eigenvector + Bartoli–Sturm SVD correction
//   lina       eigenvector + closed-form correction (Wu et al. Proposition 1)
//   opta       optimal algebraic solution by its dual (default for algebraic methods)
//   opta-enum  optimal algebraic solution by enumerating all stationary points (slow cross-check)
using LineTriangulator = LineTriangulation (*)(const std::vector<LineObservation>& views);

// nullptr for an unknown name.
LineTriangulator FindLineTriangulator(const std::string& name);
std::vector<std::string> LineTriangulatorNames();

// The same methods taking the options every line method shares (degenerate tracks:
// LineTriangulationOptions, algebraic_line_problem.h); LineTriangulator is the same with the defaults.
using ConfigurableLineTriangulator = LineTriangulation (*)(const std::vector<LineObservation>& views,
                                                           const LineTriangulationOptions& options);
// nullptr for an unknown name.
ConfigurableLineTriangulator FindConfigurableLineTriangulator(const std::string& name);

// The registry behind the Find functions, for plugins to add methods to (plugins/ceres adds `ml`:
// FindLineTriangulatorWithCeres) and for Registry::Get's message naming the known methods.
struct LineMethod {
  LineTriangulator triangulate = nullptr;
  ConfigurableLineTriangulator configurable = nullptr;
};
Registry<LineMethod>& LineTriangulators();

}  // namespace plucker
