#pragma once

// "1 camera", "2 cameras": a count with its noun in the number it takes, for the lines plucker prints.
// English plurals of the nouns plucker counts only (an "s" added unless `plural` is given).

#include <string>

namespace plucker {

inline std::string Counted(long long count, const std::string& noun, const std::string& plural = "") {
  return std::to_string(count) + " " + (count == 1 ? noun : plural.empty() ? noun + "s" : plural);
}

}  // namespace plucker
