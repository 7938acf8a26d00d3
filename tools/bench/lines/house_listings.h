#pragma once

// plucker_line_bench house's listings, for looking into what the judge calls wrong (docs/line_matching.md):
//   ListImpureTracks (--list-impure): every judged track with a wrong member, member by member, and counts
//     of the wrong members in views where VGG does not annotate their line and of those with another
//     line's label;
//   ListMissingLines (--list-missing): every VGG line that no pure track recovers, with where its
//     labelled segments went;
//   TraceRow (--trace-row ROW): how matching treated one VGG row's labelled segments, pair by pair.
#include "house_run.h"

namespace plucker {
namespace line_bench {

void ListImpureTracks(const House& house, const HouseRun& run);
void ListMissingLines(const House& house, const HouseRun& run);
void TraceRow(const House& house, const HouseRun& run, colmap::line3D_t row);

}  // namespace line_bench
}  // namespace plucker
