#include "plucker/triangulation/point_triangulators.h"

#include "plucker/triangulation/point_dlt.h"
#include "plucker/triangulation/point_ml.h"
#include "plucker/triangulation/point_trifocal.h"
#include "plucker/triangulation/point_trifocal_dense.h"
#include "plucker/triangulation/point_two_view.h"

namespace plucker {

Registry<PointTriangulator>& PointTriangulators() {
  static Registry<PointTriangulator>* registry = [] {
    auto* r = new Registry<PointTriangulator>("point triangulation method");
    r->Add("trifocal", &TriangulatePointTrifocal);
    r->Add("dlt", &TriangulatePointDlt);
    r->Add("two-view", &TriangulatePointTwoView);
    r->Add("ml", &TriangulatePointMl);
    r->Add("trifocal-dense", &TriangulatePointTrifocalDense);
    return r;
  }();
  return *registry;
}

PointTriangulator FindPointTriangulator(const std::string& name) {
  const PointTriangulator* method = PointTriangulators().Find(name);
  return method ? *method : nullptr;
}

bool PointTriangulatorTakesExactlyTwoViews(PointTriangulator triangulate) {
  return triangulate == static_cast<PointTriangulator>(&TriangulatePointTwoView);
}

std::vector<std::string> PointTriangulatorNames() { return PointTriangulators().Names(); }

}  // namespace plucker
