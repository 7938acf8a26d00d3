#pragma once

// A directory written as one unit: a reader (COLMAP, plucker, a script) sees either the directory as it
// was or the complete new one — never new files beside old ones, never half a model — whatever happens
// to the writer (killed, disk full, a failed rename). Linux only (renameat2).
//
// How:
//  1. Temporaries of this directory left by writers that died (siblings ".<name>.tmp-<pid>-<n>" and
//     ".<name>.old-<pid>-<n>" whose process no longer exists) are removed.
//  2. Every file is written into a fresh temporary sibling directory ".<name>.tmp-<pid>-<n>" (same file
//     system, so the final rename is atomic), each checked to its last byte and closed.
//  3. Entries of an existing directory that the new unit neither writes nor lists as superseded are kept:
//     recreated in the temporary by hard links (files), as links (symbolic links) and recursively
//     (subdirectories) — nothing is copied, and plucker never deletes what it did not write. Any other
//     kind of entry (a socket, a device) refuses the write, naming it, before anything moves.
//  4. The temporary is renamed into place: renameat2(RENAME_NOREPLACE) when `directory` does not exist,
//     renameat2(RENAME_EXCHANGE) — an atomic swap — when it does; the old contents, now under the
//     temporary's name, are then removed. (A file system without RENAME_EXCHANGE gets two renames, old
//     aside then new in place: the directory is briefly absent there, never mixed.)
// No fsync: this guards against interrupted or failed writers, not against power loss.
// Writers that may run at the same time serialise with DirectoryLock (directory_lock.h); this function
// takes no lock itself.

#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/write_fault.h"  // the test hook, for tests of these writes

namespace plucker {
namespace colmap {

struct DirectoryContents {
  // The files of the unit, names relative to the directory (no subdirectories: a name holds no '/').
  std::vector<FileContents> files;
  // Names that the unit replaces and that must not survive from an existing directory even when the
  // unit does not write them (e.g. the model files of the other format, a stale evaluation.json).
  std::vector<std::string> superseded;
};

// Writes `contents` as `directory` (created with its parents if needed, replaced if it exists; a
// symbolic link is followed and its target replaced). On failure the directory is as it was and no
// temporary is left; the message names the file or directory and gives the system's error text.
Status WriteDirectoryAtomically(const std::string& directory, const DirectoryContents& contents);

}  // namespace colmap
}  // namespace plucker
