#include "plucker/triangulation/point_triangulators.h"

#include "plucker/triangulation/point_dlt.h"
#include "plucker/triangulation/point_ml.h"
#include "plucker/triangulation/point_trifocal.h"
#include "plucker/triangulation/point_trifocal_dense.h"
#include "plucker/triangulation/point_two_view.h"

namespace plucker {

namespace {

struct Entry {
  const char* name;
  PointTriangulator triangulate;
};

const Entry kRegistry[] = {
    {"trifocal", &TriangulatePointTrifocal},
    {"dlt", &TriangulatePointDlt},
    {"two-view", &TriangulatePointTwoView},
    {"ml", &TriangulatePointMl},
    {"trifocal-dense", &TriangulatePointTrifocalDense},
};

}  // namespace

PointTriangulator FindPointTriangulator(const std::string& name) {
  for (const Entry& entry : kRegistry) {
    if (name == entry.name) return entry.triangulate;
  }
  return nullptr;
}

bool PointTriangulatorTakesExactlyTwoViews(PointTriangulator triangulate) {
  return triangulate == static_cast<PointTriangulator>(&TriangulatePointTwoView);
}

std::vector<std::string> PointTriangulatorNames() {
  std::vector<std::string> names;
  for (const Entry& entry : kRegistry) names.emplace_back(entry.name);
  return names;
}

}  // namespace plucker
