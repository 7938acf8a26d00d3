#pragma once

// A valid matching task and its result, on a small simulated model, for the task
// harness (map_lines_task_fuzzer.cc) and its seeds (make_fuzz_seeds.cc). Tasks open with a header that
// names the plucker version; the harness keeps a valid header and fuzzes what follows it, and the
// seeds hold only that part, so that they do not change with the version.
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_support.h"
#include "plucker/matching/match_model_lines.h"
#include "plucker/steps/map_lines_tasks.h"

namespace plucker::fuzz {

struct TaskSample {
  std::string task;    // a matching task of the base model's first image
  std::string result;  // what RunMatchingTask makes of it
};

inline TaskSample BaseMatchingTask() {
  // Not BaseModel(): its 3 views share too few points to be neighbours, and the task would match no pair.
  simulation::SimulationOptions options;
  options.views = 4;
  options.points = 40;
  options.lines = 12;
  options.seed = 5;
  colmap::Reconstruction input, model;
  std::string error;
  if (!simulation::SimulateModels(options, &input, &model, &error)) {
    std::fprintf(stderr, "fuzz: cannot simulate the task's model: %s\n", error.c_str());
    std::abort();
  }
  matching::LineMatchingSetup setup;
  matching::LineMatchingReport report;
  TaskSample sample;
  if (!matching::PrepareLineMatching(model, nullptr, matching::LineMatchingOptions(), &setup, &report)) {
    std::fprintf(stderr, "fuzz: cannot prepare the base model's matching: %s\n", report.message.c_str());
    std::abort();
  }
  sample.task = steps::EncodeMatchingTask(setup, 0, setup.options);
  Require(!steps::PairsLedBy(setup, 0).empty(), "the seed task matches image pairs");
  Require(steps::RunMatchingTask(sample.task, &sample.result).ok(), "the base model's matching task runs");
  return sample;
}

// The length of the header (a length-prefixed string) that opens a task or a result.
inline size_t HeaderBytes(const std::string& bytes) {
  uint64_t length = 0;
  std::memcpy(&length, bytes.data(), sizeof(length));
  return sizeof(length) + static_cast<size_t>(length);
}

}  // namespace plucker::fuzz
