// The matching task's bytes (map_lines_tasks.h) on a small simulated model, without ../shared: a task
// runs; options a worker cannot use are refused naming the field; a flag byte that is neither 0 nor 1
// is a task that does not decode, never a bool that is neither (map_lines_job_test.cc has the house).
#include "plucker/steps/map_lines_tasks.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "plucker/matching/match_model_lines.h"
#include "plucker/simulation/model_simulation.h"

namespace plucker::steps {
namespace {

class MatchingTaskBytesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    simulation::SimulationOptions options;
    options.views = 4;
    options.points = 40;
    options.lines = 12;
    options.seed = 5;
    colmap::Reconstruction input;
    std::string error;
    ASSERT_TRUE(simulation::SimulateModels(options, &input, &model_, &error)) << error;
    matching::LineMatchingReport report;
    ASSERT_TRUE(matching::PrepareLineMatching(model_, nullptr, matching::LineMatchingOptions(), &setup_, &report))
        << report.message;
  }
  // Where the options start in a task: after its header (a length-prefixed string) and the image id.
  static size_t OptionsOffset(const std::string& task) {
    uint64_t header = 0;
    std::memcpy(&header, task.data(), sizeof(header));
    return sizeof(header) + header + sizeof(colmap::image_t);
  }
  colmap::Reconstruction model_;
  matching::LineMatchingSetup setup_;
};

TEST_F(MatchingTaskBytesTest, ATaskRunsAndItsResultDecodes) {
  std::string result;
  ASSERT_TRUE(RunMatchingTask(EncodeMatchingTask(setup_, 0, setup_.options), &result).ok());
  MatchingTaskResult decoded;
  ASSERT_TRUE(DecodeMatchingResult(result, &decoded).ok());
  EXPECT_EQ(decoded.pairs, PairsLedBy(setup_, 0));
}

TEST_F(MatchingTaskBytesTest, OptionsAWorkerCannotUseAreRefusedByName) {
  matching::LineMatchingOptions options = setup_.options;
  options.min_overlap = std::numeric_limits<double>::quiet_NaN();
  std::string result;
  const Status status = RunMatchingTask(EncodeMatchingTask(setup_, 0, options), &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("min_overlap"), std::string::npos) << status.message();
}

TEST_F(MatchingTaskBytesTest, AFlagByteOtherThanZeroOrOneDoesNotDecode) {
  const std::string task = EncodeMatchingTask(setup_, 0, setup_.options);
  // require_positive_depth, the first flag: after two ints and three doubles (line_matching_option_fields.h).
  const size_t flag = OptionsOffset(task) + 2 * sizeof(int) + 3 * sizeof(double);
  ASSERT_EQ(task[flag], 1);  // true by default
  std::string corrupt = task, result;
  corrupt[flag] = 2;
  const Status status = RunMatchingTask(corrupt, &result);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("does not decode"), std::string::npos) << status.message();
  corrupt[flag] = 0;  // a valid flag: the task runs
  EXPECT_TRUE(RunMatchingTask(corrupt, &result).ok());
}

}  // namespace
}  // namespace plucker::steps
