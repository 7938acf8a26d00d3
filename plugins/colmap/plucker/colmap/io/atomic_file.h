#pragma once

#include <string>
#include <utility>
#include <vector>

#include "plucker/base/status.h"

namespace plucker {
namespace colmap {

// Writes files so that a reader never sees a half-written one: each file's contents go to a temporary
// file in the destination's directory (same file system, so the rename is atomic), and only when all
// temporaries are complete are they renamed over their destinations. On failure the temporaries are
// removed and the destinations are left as they were. No fsync: this guards against interrupted or
// failed writes, not against power loss.
//
// `stale_paths` are deleted (if they exist) after the temporaries are complete and before the first
// rename, so that no moment exists where new files sit beside stale ones that contradict them.
struct FileContents {
  std::string path;
  std::string contents;
};
Status WriteFilesAtomically(const std::vector<FileContents>& files, const std::vector<std::string>& stale_paths = {});

// Reads a whole file into `contents` (binary, no newline conversion).
Status ReadWholeFile(const std::string& path, std::string* contents);

}  // namespace colmap
}  // namespace plucker
