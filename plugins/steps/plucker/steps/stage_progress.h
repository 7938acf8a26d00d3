#pragma once

// How a step reports progress: `progress(stage, done, total)` now and then, from the calling thread,
// e.g. ("triangulate lines", 120, 400). Stages are named in each step's header. May be empty. The step
// prints nothing itself: the command line draws a progress line from these calls, Python logs them.

#include <functional>
#include <string>

namespace plucker {
namespace colmap {
struct Reconstruction;
}  // namespace colmap
namespace steps {

using StageProgress = std::function<void(const std::string& stage, int done, int total)>;

// The model as a pipeline's stage left it, for a viewer's timeline (plucker.view's "stage" timeline):
// `snapshot(stage, model)` once per stage, from the calling thread, with `stage` one of
//   "detected"      the detected segments, in no track
//   "matched"       the segments with their tracks' LINE3D_IDs, no 3D lines yet
//   "triangulated"  the first 3D lines
//   "refined"       the final model
// A step calls it for the stages it runs (MapLines all four, BuildLineMap the last three). May be empty;
// the model is the step's working copy, valid during the call only.
using StageSnapshot = std::function<void(const std::string& stage, const colmap::Reconstruction& model)>;

}  // namespace steps
}  // namespace plucker
