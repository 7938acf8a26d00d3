#include "plucker/triangulation/point_triangulation_result.h"

namespace plucker {

const char* ToString(PointTriangulationStatus status) {
  switch (status) {
    case PointTriangulationStatus::kOk: return "ok";
    case PointTriangulationStatus::kBehindCamera: return "behind-camera";
    case PointTriangulationStatus::kAtInfinity: return "at-infinity";
    case PointTriangulationStatus::kDegenerate: return "degenerate";
    case PointTriangulationStatus::kFailed: return "failed";
  }
  return "unknown";
}

}  // namespace plucker
