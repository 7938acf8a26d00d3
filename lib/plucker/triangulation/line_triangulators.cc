#include "plucker/triangulation/line_triangulators.h"

#include "plucker/triangulation/line_lin.h"
#include "plucker/triangulation/line_lina.h"
#include "plucker/triangulation/line_opta.h"
#include "plucker/triangulation/line_opta_candidates.h"

namespace plucker {

namespace {

struct Entry {
  const char* name;
  LineTriangulator triangulate;
  ConfigurableLineTriangulator configurable;
};

constexpr Entry kRegistry[] = {
    {"lin", &TriangulateLineLin, &TriangulateLineLin},
    {"lina", &TriangulateLineLina, &TriangulateLineLina},
    {"opta", &TriangulateLineOpta, &TriangulateLineOpta},
    {"opta-enum", &TriangulateLineOptaEnumerate, &TriangulateLineOptaEnumerate},
};

}  // namespace

LineTriangulator FindLineTriangulator(const std::string& name) {
  for (const Entry& entry : kRegistry) {
    if (name == entry.name) return entry.triangulate;
  }
  return nullptr;
}

ConfigurableLineTriangulator FindConfigurableLineTriangulator(const std::string& name) {
  for (const Entry& entry : kRegistry) {
    if (name == entry.name) return entry.configurable;
  }
  return nullptr;
}

std::vector<std::string> LineTriangulatorNames() {
  std::vector<std::string> names;
  for (const Entry& entry : kRegistry) names.emplace_back(entry.name);
  return names;
}

}  // namespace plucker
