// libFuzzer harness: the bytes a cluster's map-lines tasks carry (plucker/steps/map_lines_tasks.h).
// The first byte picks what reads the rest:
//   0  RunMatchingTask on the bytes as they are;
//   1  DecodeMatchingResult, 2  DecodeImageDetection, on the bytes as they are;
//   3  RunMatchingTask on a valid task's header followed by the bytes (what libFuzzer would otherwise
//      spend its time guessing: the header names the plucker build);
//   4  DecodeMatchingResult on a valid result's header followed by the bytes.
// Whatever the bytes, nothing crashes or reads out of bounds; a refused task says why; a task that runs
// gives a result that decodes, with one entry per pair it named.
// (Detection tasks are not fuzzed here: they read image files from a path in the task; the image bytes
// are image_header_fuzzer.cc's.)
#include <cstdint>
#include <string>

#include "map_lines_task_seeds.h"

namespace {

using namespace plucker;

void MatchingTask(const std::string& task) {
  std::string result;
  const Status status = steps::RunMatchingTask(task, &result);
  if (!status.ok()) {
    fuzz::Require(!status.message().empty(), "a refused task says why");
    return;
  }
  steps::MatchingTaskResult decoded;
  fuzz::Require(steps::DecodeMatchingResult(result, &decoded).ok(), "a task's result decodes");
  fuzz::Require(decoded.pairs.size() == decoded.matches.size(), "one entry of matches per pair");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fuzz::TaskSample sample = fuzz::BaseMatchingTask();
  if (size == 0) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 5) {
    case 0: MatchingTask(rest); break;
    case 1: {
      steps::MatchingTaskResult result;
      (void)steps::DecodeMatchingResult(rest, &result);
      break;
    }
    case 2: {
      opencv::ImageDetection detection;
      (void)steps::DecodeImageDetection(rest, &detection);
      break;
    }
    case 3: MatchingTask(sample.task.substr(0, fuzz::HeaderBytes(sample.task)) + rest); break;
    case 4: {
      steps::MatchingTaskResult result;
      (void)steps::DecodeMatchingResult(sample.result.substr(0, fuzz::HeaderBytes(sample.result)) + rest, &result);
      break;
    }
  }
  return 0;
}
