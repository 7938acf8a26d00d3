#pragma once

// The triangulation methods, shared by `triangulate` and `run`: --lines METHOD (the line registry with
// the Ceres plugin's `ml`) and --points METHOD (the point registry, or `none` to keep the input points).
namespace CLI {
class App;
}

namespace plucker::cli {

struct TriangulateOptions;  // model_pipeline.h

void AddTriangulationOptions(CLI::App* app, TriangulateOptions* options);

}  // namespace plucker::cli
