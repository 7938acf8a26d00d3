#include "option_checks.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace plucker::cli {

namespace {

std::string Joined(const std::vector<std::string>& names, const char* separator, const char* last) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? last : separator;
    out += names[i];
  }
  return out;
}

// "{a,b,c}", as CLI11's IsMember shows a set.
std::string SetDescription(const std::vector<std::string>& names) { return "{" + Joined(names, ",", ",") + "}"; }

bool Contains(const std::vector<std::string>& names, const std::string& value) {
  for (const std::string& name : names) {
    if (name == value) return true;
  }
  return false;
}

std::string BoundDescription(const std::string& min) {
  return min == "0" ? "NONNEGATIVE" : min == "1" ? "POSITIVE" : ">=" + min;
}

}  // namespace

CLI::Validator IntegerAtLeast(long min) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long value = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno != 0 || value > INT_MAX || value < INT_MIN) {
          return "expects an integer, got '" + text + "'";
        }
        if (value < min) return "must be at least " + std::to_string(min) + ", got " + text;
        return "";
      },
      BoundDescription(std::to_string(min)));
}

CLI::Validator IntegerInRange(long min, long max) {
  const CLI::Validator at_least = IntegerAtLeast(min);
  return CLI::Validator(
      [at_least, max](std::string& text) -> std::string {
        std::string copy = text;
        if (std::string error = at_least(copy); !error.empty()) return error;
        if (std::strtoll(text.c_str(), nullptr, 10) > max)
          return "must be at most " + std::to_string(max) + ", got " + text;
        return "";
      },
      "[" + std::to_string(min) + "," + std::to_string(max) + "]");
}

CLI::Validator UnsignedInteger() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        char* end = nullptr;
        errno = 0;
        if (digits) std::strtoull(text.c_str(), &end, 10);
        if (!digits || errno != 0) return "expects an integer in 0...2^64-1, got '" + text + "'";
        return "";
      },
      "NONNEGATIVE");
}

CLI::Validator FiniteAtLeast(double min) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", min);
  const std::string bound = buffer;
  return CLI::Validator(
      [min, bound](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(value)) return "expects a finite number, got '" + text + "'";
        if (value < min) return "must be at least " + bound + ", got " + text;
        return "";
      },
      BoundDescription(bound));
}

CLI::Validator FinitePositive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(value)) return "expects a finite number, got '" + text + "'";
        if (!(value > 0.0)) return "must be positive, got " + text;
        return "";
      },
      "POSITIVE");
}

CLI::Validator FiniteInRange(double above, double at_most) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "(%g, %g]", above, at_most);
  const std::string range = buffer;
  std::snprintf(buffer, sizeof(buffer), "(%g,%g]", above, at_most);  // --help shows no spaces in a type
  const std::string description = buffer;
  return CLI::Validator(
      [above, at_most, range](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(value)) return "expects a finite number, got '" + text + "'";
        if (!(value > above && value <= at_most)) return "must be in " + range + ", got " + text;
        return "";
      },
      description);
}

CLI::Validator OneOf(const std::vector<std::string>& names) {
  return CLI::Validator(
      [names](std::string& text) -> std::string {
        if (Contains(names, text)) return "";
        return "must be " + Joined(names, ", ", " or ") + ", got '" + text + "'";
      },
      SetDescription(names));
}

CLI::Validator MethodName(const std::string& kind, const std::vector<std::string>& names) {
  return CLI::Validator(
      [kind, names](std::string& text) -> std::string {
        if (Contains(names, text)) return "";
        // The words of Registry::Get (lib/plucker/base/registry.h): one message for a name, whoever checks it.
        return "unknown " + kind + " '" + text + "' (known: " + Joined(names, ", ", ", ") + ")";
      },
      SetDescription(names));
}

}  // namespace plucker::cli
