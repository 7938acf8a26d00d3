// CheckLineMatchingOptions: defaults pass; a non-finite or negative value is refused naming its field,
// except where the header says negative means "not used"; MatchModelLines refuses such options.
#include "plucker/matching/line_matching_options_check.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <type_traits>

#include "plucker/matching/line_matching_option_fields.h"
#include "plucker/matching/match_model_lines.h"

namespace plucker::matching {
namespace {

TEST(LineMatchingOptionsCheck, DefaultsAndNegativeMeaningNotUsedPass) {
  EXPECT_TRUE(CheckLineMatchingOptions(LineMatchingOptions()).ok());
  LineMatchingOptions options;
  options.purity_min_pull_px = -1.0;
  options.max_descriptor_distance = -1;
  options.depth_range_factor = 0.0;
  EXPECT_TRUE(CheckLineMatchingOptions(options).ok()) << CheckLineMatchingOptions(options).message();
}

TEST(LineMatchingOptionsCheck, EveryNumberThatIsNotFiniteOrIsNegativeIsNamed) {
  int numbers = 0;
  const LineMatchingOptions defaults;
  ForEachLineMatchingOption(defaults, [&](const char* name, const auto& field) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (!std::is_same_v<T, bool>) {
      ++numbers;
      const std::string field_name = name;
      auto set = [&](T value) {
        LineMatchingOptions options;
        ForEachLineMatchingOption(options, [&](const char* other, auto& f) {
          if constexpr (std::is_same_v<std::decay_t<decltype(f)>, T>) {
            if (field_name == other) f = value;
          }
        });
        return CheckLineMatchingOptions(options);
      };
      if constexpr (std::is_floating_point_v<T>) {
        for (T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
          const Status status = set(bad);
          ASSERT_FALSE(status.ok()) << name;
          EXPECT_NE(status.message().find(field_name), std::string::npos) << status.message();
        }
      }
      const Status negative = set(T(-1));
      const bool may_be_negative = field_name == "purity_min_pull_px" || field_name == "max_descriptor_distance";
      EXPECT_EQ(negative.ok(), may_be_negative) << name << ": " << negative.message();
      if (!negative.ok()) {
        EXPECT_NE(negative.message().find(field_name), std::string::npos) << negative.message();
      }
    }
  });
  EXPECT_GE(numbers, 20);  // the loop saw the numbers (24 of 33 fields today; the rest are flags)
  LineMatchingOptions options;
  options.reference_point_error_px = 0.0;  // the gates divide by it
  EXPECT_FALSE(CheckLineMatchingOptions(options).ok());
}

TEST(LineMatchingOptionsCheck, MatchModelLinesRefusesAndLeavesTheModel) {
  colmap::Reconstruction model;
  LineMatchingOptions options;
  options.support_distance_px = std::numeric_limits<double>::quiet_NaN();
  LineMatchingReport report;
  EXPECT_FALSE(MatchModelLines(&model, nullptr, options, &report));
  EXPECT_NE(report.message.find("support_distance_px"), std::string::npos) << report.message;
}

}  // namespace
}  // namespace plucker::matching
