#include "plucker/steps/output_rule.h"

#include <filesystem>

namespace plucker {
namespace steps {

namespace fs = std::filesystem;

namespace {

// The path with symlinks and dot components resolved as far as it exists; the lexical form of the
// rest. Empty when it cannot be resolved (a symlink loop): such an output is refused by the caller.
fs::path Resolved(const std::string& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) return {};
  fs::path resolved = fs::weakly_canonical(absolute, ec);
  if (ec) return {};
  return resolved.lexically_normal();
}

// Whether `inner` is `outer` or lies below it, component by component (so /a/bc is not inside /a/b).
bool IsSameOrInside(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty() && std::next(o) == outer.end()) break;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

// An existing output file that is a hard link to `input` or, for an input directory, to a file in it.
bool IsHardLinkOf(const fs::path& output, const fs::path& input) {
  std::error_code ec;
  if (!fs::is_regular_file(output, ec) || fs::hard_link_count(output, ec) < 2 || ec) return false;
  if (fs::is_regular_file(input, ec)) return fs::equivalent(output, input, ec);
  if (!fs::is_directory(input, ec)) return false;
  for (fs::recursive_directory_iterator it(input, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && fs::equivalent(output, it->path(), ec)) return true;
  }
  return false;
}

}  // namespace

Status CheckOutputIsNotInput(const std::string& option, const std::string& output,
                             const std::vector<std::string>& inputs) {
  const std::string named = option + " " + output;
  const fs::path out = Resolved(output);
  if (out.empty()) return Status::Error(named + " cannot be resolved (a symlink loop?)");
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    const fs::path in = Resolved(input);
    if (in.empty()) continue;  // the input's own reader names it
    if (out == in) return Status::Error(named + " is the input " + input + "; inputs are never written");
    if (IsSameOrInside(out, in)) {
      return Status::Error(named + " is inside the input " + input + "; inputs are never written");
    }
    if (IsHardLinkOf(out, in)) {
      return Status::Error(named + " is a hard link to " +
                           (fs::is_directory(in) ? "a file of the input " : "the input ") + input +
                           "; inputs are never written");
    }
  }
  return Status::Ok();
}

}  // namespace steps
}  // namespace plucker
