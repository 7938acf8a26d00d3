#pragma once

// VGG's reference 3D line file (<prefix>.l3d, or l3d in the variant layout, see vgg_dataset.h): one
// segment per row, "X0 Y0 Z0 X1 Y1 Z1" (extra columns ignored). Read as segment id = row + 1 (the ids
// that import-vgg gives the reference lines), in VGG's own frame: import-vgg writes the same lines in
// a mirrored frame (z → −z) when VGG's cameras are mirrored, so compare an .l3d read here with other
// maps in VGG's frame, or use import-vgg's `reference` model.
#include <string>

#include "plucker/base/status.h"
#include "plucker/formats/line_map.h"

namespace plucker::formats {

Status ReadVggL3d(const std::string& path, formats::LineMapFile* map);

}  // namespace plucker::formats
