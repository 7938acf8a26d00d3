#include "plucker/triangulation/line_triangulation_result.h"

namespace plucker {

const char* ToString(TriangulationStatus status) {
  switch (status) {
    case TriangulationStatus::kOk: return "ok";
    case TriangulationStatus::kDegenerate: return "degenerate";
    case TriangulationStatus::kFailed: return "failed";
  }
  return "unknown";
}

}  // namespace plucker
