#pragma once

// The line-matching options shared by `match-lines`, `map-lines` and `run --images`: the thresholds of
// plucker/pipeline/line_matching/line_matching_options.h that a user may want to change, with its
// defaults (the numbers in the README were measured with them).
#include "plucker/pipeline/line_matching/line_matching_options.h"

namespace CLI {
class App;
}

namespace plucker::cli {

void AddLineMatchingOptions(CLI::App* app, pipeline::LineMatchingOptions* options);

}  // namespace plucker::cli
