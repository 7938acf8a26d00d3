#include "command_line.h"

#include "plucker/colmap/io/atomic_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace plucker::cli {

namespace {

bool Contains(const std::vector<std::string>& list, const std::string& name) {
  for (const std::string& entry : list) {
    if (entry == name) return true;
  }
  return false;
}

}  // namespace

Arguments::Arguments(int argc, char** argv, const std::vector<std::string>& valued,
                     const std::vector<std::string>& flags) {
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      error_ = "unexpected argument '" + arg + "'";
      return;
    }
    const std::string name = arg.substr(2);
    if (Contains(flags, name)) {
      values_[name] = "";
    } else if (Contains(valued, name)) {
      if (i + 1 >= argc) {
        error_ = "option --" + name + " needs a value";
        return;
      }
      values_[name] = argv[++i];
    } else {
      error_ = "unknown option --" + name;
      return;
    }
  }
}

std::string Arguments::Get(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

int Arguments::GetInt(const std::string& name, int fallback) {
  if (!Has(name)) return fallback;
  const std::string text = values_[name];
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || value < -(1L << 30) || value > (1L << 30)) {
    error_ = "option --" + name + " expects an integer, got '" + text + "'";
    return fallback;
  }
  return static_cast<int>(value);
}

double Arguments::GetDouble(const std::string& name, double fallback) {
  if (!Has(name)) return fallback;
  const std::string text = values_[name];
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    error_ = "option --" + name + " expects a finite number, got '" + text + "'";
    return fallback;
  }
  return value;
}

bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error) {
  const colmap::Status status = colmap::WriteFilesAtomically({{path, contents}});
  if (!status.ok()) *error = status.message();
  return status.ok();
}

bool MakeDirectories(const std::string& path, std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) {
    *error = "cannot create directory " + path + ": " + ec.message();
    return false;
  }
  return true;
}

}  // namespace plucker::cli
