#pragma once

// An exclusive lock on an output directory, so that two writers (two `plucker run` on one --output)
// cannot both write it: the second is refused with a message naming the first, instead of one silently
// replacing the other's result (or, with --overwrite, mixing the two).
//
// The lock is flock(LOCK_EX | LOCK_NB) on a hidden file beside the directory, "<parent>/.<name>.lock"
// (beside, not inside: the directory itself is replaced as a whole, atomic_directory.h). The file holds
// the pid of the holder, for the message. The kernel releases the lock when the holder exits, however
// it exits (kill -9 included), so a crashed writer never blocks the next one. The lock file is left in
// place: deleting it would let a waiting writer and a new one lock two different files.
// Locks are per open file: a second DirectoryLock on the same directory in one process is refused too.

#include <string>

#include "plucker/base/status.h"

namespace plucker {
namespace colmap {

class DirectoryLock {
 public:
  DirectoryLock() = default;
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  DirectoryLock(DirectoryLock&& other) noexcept;
  DirectoryLock& operator=(DirectoryLock&& other) noexcept;

  // Takes the lock on `directory` (its parent is created if needed). Fails without waiting when another
  // process (or another DirectoryLock) holds it, naming the directory and the holder's pid.
  static Status Acquire(const std::string& directory, DirectoryLock* lock);

  bool held() const { return fd_ >= 0; }
  void Release();

 private:
  int fd_ = -1;
};

// The lock file of `directory`: <parent>/.<name>.lock.
std::string LockFilePath(const std::string& directory);

}  // namespace colmap
}  // namespace plucker
