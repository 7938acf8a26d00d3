#pragma once

// The one rule every writer follows (model directories, PNGs, PLY/OBJ, JSON; CLI and Python): an
// output path that is an input, lies inside one, or aliases one (a symlink, "..", a hard link to an
// input file) is refused before any work, with or without --overwrite. Inputs are files or directories;
// each is compared after resolving symlinks and "." / ".." (std::filesystem::weakly_canonical), so an
// output that does not exist yet is compared by the path it would have.

#include <string>
#include <vector>

#include "plucker/base/status.h"

namespace plucker {
namespace steps {

// `option` names the output as the user gave it ("--output", "--json"); `inputs` are the paths read by
// the command (empty strings are ignored). The message names the output and the input it would write.
Status CheckOutputIsNotInput(const std::string& option, const std::string& output,
                             const std::vector<std::string>& inputs);

}  // namespace steps
}  // namespace plucker
