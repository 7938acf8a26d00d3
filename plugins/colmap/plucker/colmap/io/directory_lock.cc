#include "plucker/colmap/io/directory_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace plucker {
namespace colmap {

namespace fs = std::filesystem;

std::string LockFilePath(const std::string& directory) {
  fs::path path = fs::path(directory).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    const fs::path target = fs::canonical(path, ec);  // the directory that gets replaced
    if (!ec) path = target;
  }
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  return (parent / ("." + path.filename().string() + ".lock")).string();
}

DirectoryLock::~DirectoryLock() { Release(); }

DirectoryLock::DirectoryLock(DirectoryLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

DirectoryLock& DirectoryLock::operator=(DirectoryLock&& other) noexcept {
  if (this != &other) {
    Release();
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

void DirectoryLock::Release() {
  if (fd_ >= 0) ::close(fd_);  // closing the file releases the flock
  fd_ = -1;
}

Status DirectoryLock::Acquire(const std::string& directory, DirectoryLock* lock) {
  lock->Release();
  const std::string path = LockFilePath(directory);
  std::error_code ec;
  fs::create_directories(fs::path(path).parent_path(), ec);
  if (ec) return Status::Error(fs::path(path).parent_path().string() + ": cannot create directory: " + ec.message());
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return Status::Error(path + ": cannot open the lock file: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int saved = errno;
    char holder[32] = {0};
    const ssize_t n = ::pread(fd, holder, sizeof(holder) - 1, 0);
    ::close(fd);
    if (saved != EWOULDBLOCK) return Status::Error(path + ": cannot lock: " + std::strerror(saved));
    std::string pid = n > 0 ? std::string(holder, static_cast<size_t>(n)) : "";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    return Status::Error(directory + " is being written by another plucker process" +
                         (pid.empty() ? std::string() : " (pid " + pid + ")") +
                         "; wait for it to finish or choose another output directory (lock: " + path + ")");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The pid is only for the message; the lock itself is held.
  }
  lock->fd_ = fd;
  return Status::Ok();
}

}  // namespace colmap
}  // namespace plucker
