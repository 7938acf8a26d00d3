#include "plucker/triangulation/line_triangulators.h"

#include "plucker/triangulation/line_lin.h"
#include "plucker/triangulation/line_lina.h"
#include "plucker/triangulation/line_opta.h"
#include "plucker/triangulation/line_opta_candidates.h"

namespace plucker {

Registry<LineMethod>& LineTriangulators() {
  static Registry<LineMethod>* registry = [] {
    auto* r = new Registry<LineMethod>("line triangulation method");
    r->Add("lin", {&TriangulateLineLin, &TriangulateLineLin});
    r->Add("lina", {&TriangulateLineLina, &TriangulateLineLina});
    r->Add("opta", {&TriangulateLineOpta, &TriangulateLineOpta});
    r->Add("opta-enum", {&TriangulateLineOptaEnumerate, &TriangulateLineOptaEnumerate});
    return r;
  }();
  return *registry;
}

LineTriangulator FindLineTriangulator(const std::string& name) {
  const LineMethod* method = LineTriangulators().Find(name);
  return method ? method->triangulate : nullptr;
}

ConfigurableLineTriangulator FindConfigurableLineTriangulator(const std::string& name) {
  const LineMethod* method = LineTriangulators().Find(name);
  return method ? method->configurable : nullptr;
}

std::vector<std::string> LineTriangulatorNames() { return LineTriangulators().Names(); }

}  // namespace plucker
