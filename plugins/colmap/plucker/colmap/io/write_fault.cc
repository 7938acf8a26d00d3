#include "plucker/colmap/io/write_fault.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace plucker {
namespace colmap {
namespace internal {
namespace {

WriteHook g_hook = nullptr;

struct EnvironmentFault {
  enum class Action { kNone, kKill, kStop, kFail } action = Action::kNone;
  long step = 0;
  long count = 0;
};

EnvironmentFault& Fault() {
  static EnvironmentFault fault = [] {
    EnvironmentFault parsed;
    const char* value = std::getenv("PLUCKER_TEST_FAULT");
    if (value == nullptr) return parsed;
    const std::string spec(value);
    const size_t colon = spec.find(':');
    if (colon == std::string::npos) return parsed;
    const std::string action = spec.substr(0, colon);
    parsed.step = std::strtol(spec.c_str() + colon + 1, nullptr, 10);
    if (action == "kill") parsed.action = EnvironmentFault::Action::kKill;
    if (action == "stop") parsed.action = EnvironmentFault::Action::kStop;
    if (action == "fail") parsed.action = EnvironmentFault::Action::kFail;
    return parsed;
  }();
  return fault;
}

bool WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written;
    size -= static_cast<size_t>(written);
  }
  return true;
}

}  // namespace

const char* ToString(WriteStep step) {
  switch (step) {
    case WriteStep::kCreateTemporary: return "create temporary";
    case WriteStep::kOpenFile: return "create file";
    case WriteStep::kWriteHalf: return "write";
    case WriteStep::kCloseFile: return "close";
    case WriteStep::kLinkKept: return "keep file";
    case WriteStep::kRename: return "rename into place";
    case WriteStep::kRemoveOld: return "remove old";
  }
  return "step";
}

WriteHook SetWriteHook(WriteHook hook) {
  const WriteHook previous = g_hook;
  g_hook = hook;
  return previous;
}

bool CheckWriteStep(WriteStep step, const std::string& path) {
  if (g_hook != nullptr && !g_hook(step, path)) {
    errno = EIO;
    return false;
  }
  EnvironmentFault& fault = Fault();
  if (fault.action == EnvironmentFault::Action::kNone || ++fault.count != fault.step) return true;
  switch (fault.action) {
    case EnvironmentFault::Action::kKill: ::kill(::getpid(), SIGKILL); break;
    case EnvironmentFault::Action::kStop: ::kill(::getpid(), SIGSTOP); break;
    case EnvironmentFault::Action::kFail: errno = EIO; return false;
    case EnvironmentFault::Action::kNone: break;
  }
  return true;
}

bool WriteNewFile(const std::string& path, const std::string& bytes, std::string* error) {
  auto fail = [&](const char* what, int fd) {
    const int saved = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(path.c_str());
    *error = path + ": " + what + ": " + std::strerror(saved);
    return false;
  };
  if (!CheckWriteStep(WriteStep::kOpenFile, path)) {
    const int saved = errno;
    *error = path + ": cannot create: " + std::strerror(saved);
    return false;
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    *error = path + ": cannot create: " + std::strerror(errno);
    return false;
  }
  const size_t half = bytes.size() / 2;
  if (!WriteAll(fd, bytes.data(), half) || !CheckWriteStep(WriteStep::kWriteHalf, path) ||
      !WriteAll(fd, bytes.data() + half, bytes.size() - half)) {
    return fail("write failed", fd);
  }
  if (!CheckWriteStep(WriteStep::kCloseFile, path)) return fail("close failed", fd);
  if (::close(fd) != 0) return fail("close failed", -1);
  return true;
}

}  // namespace internal
}  // namespace colmap
}  // namespace plucker
