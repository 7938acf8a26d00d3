#pragma once

// A registry of named methods (line and point triangulators, ...): the core registers its own, a
// plugin adds its (plugins/ceres adds the line method `ml`), and every lookup by name — the command
// line, Python, the steps — goes through Find, so that an unknown name gets the same answer everywhere:
// "unknown line triangulation method 'x' (known: lin, lina, opta, ml)".
//
// Names keep their registration order (the order help texts list them in). Registration happens
// before use (at start-up, or once under std::call_once in the plugin's lookup function); lookups may
// then run on any thread.

#include <string>
#include <utility>
#include <vector>

#include "plucker/base/status.h"

namespace plucker {

template <typename T>
class Registry {
 public:
  // `kind` names what is registered, for the messages: "line triangulation method".
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  // Adds `value` under `name`, replacing an entry of that name.
  void Add(const std::string& name, T value) {
    for (auto& [n, v] : entries_) {
      if (n == name) {
        v = std::move(value);
        return;
      }
    }
    entries_.emplace_back(name, std::move(value));
  }

  // The entry, or nullptr.
  const T* Find(const std::string& name) const {
    for (const auto& [n, v] : entries_) {
      if (n == name) return &v;
    }
    return nullptr;
  }

  // The entry in *value, or an error listing the known names.
  Status Get(const std::string& name, T* value) const {
    if (const T* found = Find(name)) {
      *value = *found;
      return Status::Ok();
    }
    return Status::Error("unknown " + kind_ + " '" + name + "' (known: " + JoinedNames() + ")");
  }

  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& entry : entries_) names.push_back(entry.first);
    return names;
  }

  std::string JoinedNames(const char* separator = ", ") const {
    std::string joined;
    for (const auto& entry : entries_) joined += (joined.empty() ? "" : separator) + entry.first;
    return joined;
  }

  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::vector<std::pair<std::string, T>> entries_;
};

}  // namespace plucker
