#include "plucker/colmap/io/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "plucker/colmap/io/write_fault.h"

namespace plucker {
namespace colmap {
namespace {

namespace fs = std::filesystem;

// Unique within the process (counter) and across processes (pid), hidden (leading dot).
std::string TemporaryPathFor(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  const fs::path target(path);
  std::ostringstream name;
  name << "." << target.filename().string() << ".tmp-" << ::getpid() << "-" << counter++;
  return (target.parent_path() / name.str()).string();
}

void RemoveQuietly(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    std::error_code ignored;
    fs::remove(p, ignored);
  }
}

}  // namespace

Status WriteFilesAtomically(const std::vector<FileContents>& files, const std::vector<std::string>& stale_paths) {
  std::vector<std::string> temporaries;
  for (const FileContents& file : files) {
    const std::string temporary = TemporaryPathFor(file.path);
    std::string error;
    if (!internal::WriteNewFile(temporary, file.contents, &error)) {
      RemoveQuietly(temporaries);
      const bool created = error.find(": cannot create:") == std::string::npos;
      return Status::Error(file.path +
                           (created ? ": cannot write temporary file " : ": cannot create temporary file ") + error);
    }
    temporaries.push_back(temporary);
  }
  for (const std::string& stale : stale_paths) {
    std::error_code error;
    fs::remove(stale, error);
    if (error) {
      RemoveQuietly(temporaries);
      return Status::Error(stale + ": cannot remove stale file: " + error.message());
    }
  }
  for (size_t i = 0; i < files.size(); ++i) {
    std::error_code error;
    if (!internal::CheckWriteStep(internal::WriteStep::kRename, files[i].path)) {
      error = std::error_code(errno, std::generic_category());
    } else {
      fs::rename(temporaries[i], files[i].path, error);
    }
    if (error) {
      RemoveQuietly(std::vector<std::string>(temporaries.begin() + static_cast<long>(i), temporaries.end()));
      return Status::Error(files[i].path + ": cannot rename " + temporaries[i] + " into place: " + error.message());
    }
  }
  return Status::Ok();
}

Status ReadWholeFile(const std::string& path, std::string* contents) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) return Status::Error(path + ": cannot open for reading: " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  if (stream.bad()) return Status::Error(path + ": read failed");
  *contents = std::move(buffer).str();
  return Status::Ok();
}

}  // namespace colmap
}  // namespace plucker
