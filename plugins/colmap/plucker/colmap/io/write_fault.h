#pragma once

// Fault injection for the atomic writers (atomic_file.h, atomic_directory.h), for tests: every step
// that touches the file system asks CheckWriteStep first, so a test can fail the writer — or kill it —
// at every write and every rename and check what a reader then finds.

#include <string>

namespace plucker {
namespace colmap {
namespace internal {

enum class WriteStep {
  kCreateTemporary,  // before creating a temporary directory
  kOpenFile,         // before creating a file
  kWriteHalf,        // after writing the first half of a file's bytes
  kCloseFile,        // before closing a complete file
  kLinkKept,         // before hard-linking a kept file of the directory being replaced
  kRename,           // before a rename (or exchange) into place
  kRemoveOld,        // after an exchange, before removing the old contents
};
const char* ToString(WriteStep step);

// A hook is called with the step and the file or directory it concerns; returning false makes the step
// fail as if the system had refused it (EIO). SetWriteHook installs one (nullptr: none) and returns the
// previous one. Not thread safe; for tests.
using WriteHook = bool (*)(WriteStep step, const std::string& path);
WriteHook SetWriteHook(WriteHook hook);

// Runs the hook, then the environment's fault: PLUCKER_TEST_FAULT=<action>:<n> makes the n-th step of
// the process (counted from 1 over all atomic writes) kill the process (kill: SIGKILL), stop it (stop:
// SIGSTOP, for tests that need a writer caught in the act; it goes on after SIGCONT) or fail (fail).
// The variable is read once. True if the step may go ahead.
bool CheckWriteStep(WriteStep step, const std::string& path);

// Creates `path` (which must not exist) with `bytes`, checking every write and the close; on failure
// removes it and returns a message naming it with the system's error text.
bool WriteNewFile(const std::string& path, const std::string& bytes, std::string* error);

}  // namespace internal
}  // namespace colmap
}  // namespace plucker
