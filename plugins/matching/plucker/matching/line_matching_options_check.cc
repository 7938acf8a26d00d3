#include "plucker/matching/line_matching_options_check.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <type_traits>

#include "plucker/matching/line_matching_option_fields.h"

namespace plucker {
namespace matching {

namespace {

// The fields ForEachLineMatchingOption visits, laid out one after the other as the compiler lays out
// a struct: the struct's size, unless a field was added without its entry in the list.
constexpr size_t ListedSize() {
  LineMatchingOptions options;
  size_t size = 0, align = 1;
  ForEachLineMatchingOption(options, [&](const char*, const auto& field) {
    using T = std::decay_t<decltype(field)>;
    size = (size + alignof(T) - 1) / alignof(T) * alignof(T) + sizeof(T);
    if (alignof(T) > align) align = alignof(T);
  });
  return (size + align - 1) / align * align;
}
static_assert(ListedSize() == sizeof(LineMatchingOptions),
              "LineMatchingOptions changed: list the new field in line_matching_option_fields.h");

bool MayBeNegative(const char* name) {
  return std::strcmp(name, "purity_min_pull_px") == 0 || std::strcmp(name, "max_descriptor_distance") == 0;
}

}  // namespace

Status CheckLineMatchingOptions(const LineMatchingOptions& options) {
  Status status = Status::Ok();
  ForEachLineMatchingOption(options, [&](const char* name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if (!status.ok() || std::is_same_v<T, bool>) return;
    const double v = static_cast<double>(value);
    const bool bad = !std::isfinite(v) || (v < 0.0 && !MayBeNegative(name)) ||
                     (std::strcmp(name, "reference_point_error_px") == 0 && !(v > 0.0));
    if (bad) {
      std::ostringstream message;
      message << "line matching option " << name << " = " << value << ": "
              << (std::strcmp(name, "reference_point_error_px") == 0 ? "must be positive"
                                                                     : "must be a finite number of at least 0");
      status = Status::Error(message.str());
    }
  });
  return status;
}

}  // namespace matching
}  // namespace plucker
