#pragma once

// How a step reports progress: `progress(stage, done, total)` now and then, from the calling thread,
// e.g. ("triangulate lines", 120, 400). Stages are named in each step's header. May be empty. The step
// prints nothing itself: the command line draws a progress line from these calls, Python logs them.

#include <functional>
#include <string>

namespace plucker {
namespace steps {

using StageProgress = std::function<void(const std::string& stage, int done, int total)>;

}  // namespace steps
}  // namespace plucker
