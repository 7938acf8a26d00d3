#include "plucker/colmap/io/atomic_directory.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>  // renameat2 (glibc ≥ 2.28)
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace plucker {
namespace colmap {
namespace {

namespace fs = std::filesystem;
using internal::CheckWriteStep;
using internal::WriteStep;

std::string SystemError(const std::string& what) { return what + ": " + std::strerror(errno); }

// ".<name>.tmp-<pid>-<n>": unique within the process (counter) and across processes (pid), hidden.
std::string TemporaryName(const std::string& name, const char* kind) {
  static std::atomic<unsigned long> counter{0};
  return "." + name + "." + kind + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// The pid in a temporary's name ".<name>.<kind>-<pid>-<n>", or 0 if `entry` is not one of `name`'s.
pid_t TemporaryOwner(const std::string& entry, const std::string& name) {
  for (const char* kind : {".tmp-", ".old-"}) {
    const std::string prefix = "." + name + kind;
    if (entry.compare(0, prefix.size(), prefix) != 0) continue;
    const char* digits = entry.c_str() + prefix.size();
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    if (end != digits && *end == '-' && pid > 0) return static_cast<pid_t>(pid);
  }
  return 0;
}

// Removes the temporaries of `name` in `parent` whose writer has died (its pid no longer exists). A
// recycled pid keeps a stale temporary until that process is gone too: harmless, it is hidden.
void RemoveStaleTemporaries(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent, ec)) {
    const pid_t owner = TemporaryOwner(entry.path().filename().string(), name);
    if (owner == 0 || owner == ::getpid()) continue;
    if (::kill(owner, 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to ask): leave it
    std::error_code ignored;
    fs::remove_all(entry.path(), ignored);
  }
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The unit's names must be plain file names, each once.
Status CheckNames(const fs::path& directory, const DirectoryContents& contents) {
  std::vector<std::string> seen;
  for (const FileContents& file : contents.files) {
    if (file.path.empty() || file.path == "." || file.path == ".." || file.path.find('/') != std::string::npos ||
        file.path.find('\0') != std::string::npos) {
      return Status::Error((directory / file.path).string() + ": not a plain file name");
    }
    if (Contains(seen, file.path)) return Status::Error((directory / file.path).string() + ": listed twice");
    seen.push_back(file.path);
  }
  return Status::Ok();
}

// Recreates `from` (an entry the new unit does not replace) under `to`: regular files by a hard link,
// symbolic links as links, directories recursively. Nothing is copied, nothing in `from` changes.
Status KeepEntry(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(from, ec);
  if (ec) return Status::Error(from.string() + ": cannot keep it in the new directory: " + ec.message());
  if (!CheckWriteStep(WriteStep::kLinkKept, to.string())) {
    return Status::Error(SystemError(from.string() + ": cannot keep it in the new directory"));
  }
  if (fs::is_symlink(status)) {
    const fs::path target = fs::read_symlink(from, ec);
    if (!ec) fs::create_symlink(target, to, ec);
    if (ec) return Status::Error(from.string() + ": cannot keep the link in the new directory: " + ec.message());
    return Status::Ok();
  }
  if (fs::is_regular_file(status)) {
    if (::link(from.c_str(), to.c_str()) != 0) {
      return Status::Error(SystemError(from.string() + ": cannot keep it in the new directory (link)"));
    }
    return Status::Ok();
  }
  if (fs::is_directory(status)) {
    if (::mkdir(to.c_str(), 0777) != 0) return Status::Error(SystemError(to.string() + ": cannot create directory"));
    for (const fs::directory_entry& entry : fs::directory_iterator(from, ec)) {
      const Status kept = KeepEntry(entry.path(), to / entry.path().filename());
      if (!kept.ok()) return kept;
    }
    if (ec) return Status::Error(from.string() + ": cannot list the directory: " + ec.message());
    return Status::Ok();
  }
  return Status::Error(from.string() +
                       ": plucker did not write it and cannot keep it (not a file, link or "
                       "directory) when it replaces the directory; move it elsewhere");
}

// Keeps, in `temporary`, every entry of the existing `old_dir` that the unit neither writes nor supersedes.
Status KeepOtherEntries(const fs::path& old_dir, const fs::path& temporary, const DirectoryContents& contents) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(old_dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool written = std::any_of(contents.files.begin(), contents.files.end(),
                                     [&](const FileContents& file) { return file.path == name; });
    if (written || Contains(contents.superseded, name)) continue;
    const Status kept = KeepEntry(entry.path(), temporary / name);
    if (!kept.ok()) return kept;
  }
  if (ec) return Status::Error(old_dir.string() + ": cannot list the directory: " + ec.message());
  return Status::Ok();
}

// Renames `temporary` to `directory`, atomically exchanging it with an existing one; on success
// `*old_contents` is where the old directory's contents now are (empty if there was none).
Status RenameIntoPlace(const fs::path& temporary, const fs::path& directory, bool existing, fs::path* old_contents) {
  old_contents->clear();
  if (!CheckWriteStep(WriteStep::kRename, directory.string())) {
    return Status::Error(SystemError(directory.string() + ": cannot rename " + temporary.string() + " into place"));
  }
  const unsigned flags = existing ? RENAME_EXCHANGE : RENAME_NOREPLACE;
  if (::renameat2(AT_FDCWD, temporary.c_str(), AT_FDCWD, directory.c_str(), flags) == 0) {
    if (existing) *old_contents = temporary;
    return Status::Ok();
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
    return Status::Error(SystemError(directory.string() + ": cannot rename " + temporary.string() + " into place"));
  }
  // No renameat2 flags on this file system: the old directory aside, then the new one in place.
  if (!existing) {
    if (::rename(temporary.c_str(), directory.c_str()) == 0) return Status::Ok();
    return Status::Error(SystemError(directory.string() + ": cannot rename " + temporary.string() + " into place"));
  }
  const fs::path aside = directory.parent_path() / TemporaryName(directory.filename().string(), "old");
  if (::rename(directory.c_str(), aside.c_str()) != 0) {
    return Status::Error(SystemError(directory.string() + ": cannot move the old directory aside"));
  }
  if (::rename(temporary.c_str(), directory.c_str()) != 0) {
    const std::string message =
        SystemError(directory.string() + ": cannot rename " + temporary.string() + " into place");
    ::rename(aside.c_str(), directory.c_str());  // put the old one back
    return Status::Error(message);
  }
  *old_contents = aside;
  return Status::Ok();
}

}  // namespace

Status WriteDirectoryAtomically(const std::string& directory_in, const DirectoryContents& contents) {
  fs::path directory = fs::path(directory_in).lexically_normal();
  if (directory.filename().empty()) directory = directory.parent_path();  // "out/" → "out"
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(directory, ec))) {
    directory = fs::canonical(directory, ec);
    if (ec) return Status::Error(directory_in + ": cannot resolve the symbolic link: " + ec.message());
  }
  const std::string name = directory.filename().string();
  if (name.empty() || name == "." || name == "..") {
    return Status::Error(directory_in + ": not a directory name that can be replaced");
  }
  Status status = CheckNames(directory, contents);
  if (!status.ok()) return status;
  const fs::path parent = directory.has_parent_path() ? directory.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) return Status::Error(parent.string() + ": cannot create directory: " + ec.message());
  const bool existing = fs::exists(directory, ec);
  if (existing && !fs::is_directory(directory, ec)) {
    return Status::Error(directory.string() + ": exists and is not a directory");
  }
  RemoveStaleTemporaries(parent, name);

  const fs::path temporary = parent / TemporaryName(name, "tmp");
  if (!CheckWriteStep(WriteStep::kCreateTemporary, temporary.string()) || ::mkdir(temporary.c_str(), 0777) != 0) {
    return Status::Error(
        SystemError(directory.string() + ": cannot create the temporary directory " + temporary.string()));
  }
  auto discard = [&](Status failure) {
    std::error_code ignored;
    fs::remove_all(temporary, ignored);
    return failure;
  };
  for (const FileContents& file : contents.files) {
    std::string error;
    if (!internal::WriteNewFile((temporary / file.path).string(), file.contents, &error)) {
      return discard(Status::Error((directory / file.path).string() + ": writing it failed (" + error + ")"));
    }
  }
  if (existing) {
    status = KeepOtherEntries(directory, temporary, contents);
    if (!status.ok()) return discard(status);
  }
  fs::path old_contents;
  status = RenameIntoPlace(temporary, directory, existing, &old_contents);
  if (!status.ok()) return discard(status);
  if (!old_contents.empty() && CheckWriteStep(WriteStep::kRemoveOld, old_contents.string())) {
    // The new directory is in place; if the old one cannot be removed now, the next writer will.
    std::error_code ignored;
    fs::remove_all(old_contents, ignored);
  }
  return Status::Ok();
}

}  // namespace colmap
}  // namespace plucker
