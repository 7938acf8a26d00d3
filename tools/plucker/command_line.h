#pragma once

#include <map>
#include <string>
#include <vector>

namespace plucker::cli {

// `--name value` and `--flag` arguments of one subcommand. Unknown names are an error so that a typo
// is never silently ignored.
class Arguments {
 public:
  // `valued` lists the options that take a value, `flags` those that do not.
  Arguments(int argc, char** argv, const std::vector<std::string>& valued,
            const std::vector<std::string>& flags);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  bool Has(const std::string& name) const { return values_.count(name) > 0; }
  std::string Get(const std::string& name, const std::string& fallback) const;
  // Parses an integer or a double; records an error naming the option on bad text.
  int GetInt(const std::string& name, int fallback);
  double GetDouble(const std::string& name, double fallback);

 private:
  std::map<std::string, std::string> values_;
  std::string error_;
};

// Writes `contents` to `path` through a temporary file in the same directory and a rename, so a reader
// never sees a half-written file. Returns false and sets `error` (naming the file) on failure.
bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error);

// Creates a directory (and parents). Returns false with a message naming it on failure.
bool MakeDirectories(const std::string& path, std::string* error);

}  // namespace plucker::cli
