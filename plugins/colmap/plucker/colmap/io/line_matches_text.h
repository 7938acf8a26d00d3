#pragma once

// line_matches.txt, written beside a model by `plucker match-lines`: the accepted pairwise segment
// matches that the line tracks were built from, with the evidence for each (see
// plucker/colmap/scene/line_match.h for what every column means). One row per match:
//   IMAGE_ID1 SEGMENT_ID1 IMAGE_ID2 SEGMENT_ID2 SCORE SUPPORT_VIEWS OVERLAP PLANE_ANGLE_DEG DESCRIPTOR_DISTANCE
//   LINE3D_ID
// '#' comments, whitespace-separated fields, 17 significant digits, −1 for "none" in
// DESCRIPTOR_DISTANCE and LINE3D_ID. The file is informative: no other plucker command needs it, and the
// tracks themselves are the LINE3D_IDs of lines2D.txt.
//
// Reading checks every row against the model (images and segments exist, IMAGE_ID1 < IMAGE_ID2, numbers
// finite and in range); errors name the file and line.

#include <string>

#include "plucker/base/status.h"
#include "plucker/colmap/scene/line_match.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {

constexpr const char kLineMatchesFileName[] = "line_matches.txt";

std::string LineMatchesText(const LineMatches& matches);
// Writes `directory`/line_matches.txt through a temporary file renamed into place (atomic_file.h).
Status WriteLineMatches(const std::string& directory, const LineMatches& matches);
// Replaces `*matches` on success.
Status ReadLineMatches(const std::string& path, const Reconstruction& model, LineMatches* matches);

}  // namespace colmap
}  // namespace plucker
