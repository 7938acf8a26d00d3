#pragma once

// Whether LineMatchingOptions (line_matching_options.h) can be used: every number finite, every
// threshold, count and scale non-negative — except purity_min_pull_px and max_descriptor_distance,
// where a negative value means "not used" — and reference_point_error_px positive (the gates divide by
// it). The error names the field and its value. MatchModelLines and PrepareLineMatching refuse options
// that fail it, and so does a cluster's matching task (steps/map_lines_tasks.h).

#include "plucker/base/status.h"
#include "plucker/matching/line_matching_options.h"

namespace plucker {
namespace matching {

Status CheckLineMatchingOptions(const LineMatchingOptions& options);

}  // namespace matching
}  // namespace plucker
