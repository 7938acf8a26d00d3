#pragma once

// Shared by the libFuzzer harnesses (tests/fuzz/*_fuzzer.cc) and the seed generator
// (make_fuzz_seeds.cc): the small model the seeds are written from, which the harnesses also hold in
// memory (the readers of images, points and lines check their references against it), and scratch files.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/simulation/model_simulation.h"

namespace plucker::fuzz {

// The reference model of a tiny simulated scene (3 OPENCV views, 6 points, 3 triangulated lines):
// every file of a model directory has rows, and the ids the seeds use.
inline colmap::Reconstruction BaseModel() {
  simulation::SimulationOptions options;
  options.views = 3;
  options.points = 6;
  options.lines = 3;
  options.camera_model = "OPENCV";
  options.width = 320;
  options.height = 240;
  options.seed = 9;
  colmap::Reconstruction input, reference;
  std::string error;
  if (!simulation::SimulateModels(options, &input, &reference, &error)) {
    std::fprintf(stderr, "fuzz: cannot simulate the base model: %s\n", error.c_str());
    std::abort();
  }
  return reference;
}

// A per-process scratch directory (in /dev/shm when there is one: the harnesses write a file per input).
inline const std::string& ScratchDirectory() {
  static const std::string dir = [] {
    const std::filesystem::path base =
        std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    const std::filesystem::path path = base / ("plucker_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path.string();
  }();
  return dir;
}

// Writes `size` bytes to `name` in the scratch directory (or in `directory`) and returns its path.
inline std::string WriteFile(const std::string& name, const uint8_t* data, size_t size,
                             const std::string& directory = ScratchDirectory()) {
  const std::string path = directory + "/" + name;
  FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
  std::fclose(file);
  return path;
}

inline std::string WriteFile(const std::string& name, const std::string& contents,
                             const std::string& directory = ScratchDirectory()) {
  return WriteFile(name, reinterpret_cast<const uint8_t*>(contents.data()), contents.size(), directory);
}

// A property the harness checks: abort (a crash libFuzzer reports, with the input) if it fails.
inline void Require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz: property failed: %s\n", what);
    std::abort();
  }
}

}  // namespace plucker::fuzz
