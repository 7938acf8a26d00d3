#pragma once

// A scratch directory per test: TEMP/<prefix>_<pid>_<test name>, removed and created empty, so that
// tests running in parallel (ctest -j) or again after a crash never see each other's files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace plucker::testing {

inline std::filesystem::path FreshTestDirectory(const std::string& prefix, bool create = true) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()) + "_" +
                                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  if (create) std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace plucker::testing
