#pragma once

// The line-matching options shared by `match-lines`, `map-lines` and `run --images`: the thresholds of
// plucker/matching/line_matching_options.h that a user may want to change, with its
// defaults (the numbers in docs/results.md and docs/line_matching.md were measured with them).
#include "plucker/matching/line_matching_options.h"

namespace CLI {
class App;
}

namespace plucker::cli {

// `with_min_length`: --min-length (the shortest segment matched); off where detection's --min-length
// sets it (map-lines, run).
void AddLineMatchingOptions(CLI::App* app, matching::LineMatchingOptions* options, bool with_min_length = true);

// map-lines' and run's --descriptor-margin (LineMatchingOptions::purity_descriptor_margin, applied by the
// line map: steps/line_map.h). Returns the option, whose count() says whether it was given (run).
CLI::Option* AddDescriptorMarginOption(CLI::App* app, matching::LineMatchingOptions* options);

}  // namespace plucker::cli
